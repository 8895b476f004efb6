# fingerjoint::stability - patient guidance: is the hand placed, spread, still, stable?
add_library(fj_stability stability_monitor.cpp)
add_library(fingerjoint::stability ALIAS fj_stability)
target_link_libraries(fj_stability PUBLIC fj_core)
fj_set_warnings(fj_stability)
