# Qt-free libraries. Each subsystem is its own target; dependencies point one way:
#   detector  <-  io  <-  (synth, eval, stereo, sources)
add_subdirectory(detector)
add_subdirectory(io)
add_subdirectory(geometry)
add_subdirectory(synth)
