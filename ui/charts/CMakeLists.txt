# fingerjoint::charts - the evaluation's figures (Qt Charts rendered into images with QPainter:
# no window and no OpenGL, so it works under QT_QPA_PLATFORM=offscreen).
add_library(fj_charts
  eval_charts.cpp
)
add_library(fingerjoint::charts ALIAS fj_charts)
target_include_directories(fj_charts PUBLIC ${PROJECT_SOURCE_DIR}/ui)
target_link_libraries(fj_charts PUBLIC fj_eval Qt6::Widgets Qt6::Charts)
fj_set_warnings(fj_charts)
