# fingerjoint::eval - accuracy evaluation against COCO labels: metrics, aggregation, report files.
# Qt-free (the plots are drawn by ui/charts).
add_library(fj_eval
  evaluation.cpp
  inputs.cpp
  metrics.cpp
  report.cpp
  runner.cpp
)
add_library(fingerjoint::eval ALIAS fj_eval)
target_link_libraries(fj_eval PUBLIC fj_core fj_io PRIVATE opencv_imgcodecs)
fj_set_warnings(fj_eval)
