# fingerjoint::sources - where frames come from: cameras, stereo cameras, video files, image folders,
# and the built-in demo scene of the synthetic generator.
add_library(fj_sources frame_source.cpp demo_source.cpp)
add_library(fingerjoint::sources ALIAS fj_sources)
target_link_libraries(fj_sources PUBLIC fj_core PRIVATE fj_synth opencv_videoio opencv_imgcodecs)
fj_set_warnings(fj_sources)
