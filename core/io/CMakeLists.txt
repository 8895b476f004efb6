# fingerjoint::io - file formats on top of the detector: detection JSON, COCO keypoint datasets.
add_library(fj_io
  coco.cpp
  label_compare.cpp
  label_csv.cpp
  result_json.cpp
)
add_library(fingerjoint::io ALIAS fj_io)
target_link_libraries(fj_io PUBLIC fj_core nlohmann_json::nlohmann_json)
fj_set_warnings(fj_io)
