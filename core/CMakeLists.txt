# Qt-free libraries. Each subsystem is its own target; dependencies point one way:
#   detector  <-  io  <-  (stability, sources, synth, eval, stereo)
add_subdirectory(detector)
add_subdirectory(io)
add_subdirectory(geometry)
add_subdirectory(synth)
add_subdirectory(stability)
add_subdirectory(sources)
add_subdirectory(eval)
