#include "io/result_json.h"

#include <cmath>

namespace fj::core {
namespace {

using json = nlohmann::ordered_json;

double r2(double v) {
  return std::round(v * 100.0) / 100.0;
}
json pt(cv::Point2f p) {
  return json::array({r2(p.x), r2(p.y)});
}
json kpt(const Keypoint& k) {
  return k.valid ? pt(k.pos) : json(nullptr);
}

json timing(const StageTimes& t) {
  return json{{"preprocessing", r2(t.preprocessing_ms * 10) / 10},
              {"centre_rotation", r2(t.centre_rotation_ms * 10) / 10},
              {"tips_gaps", r2(t.tips_gaps_ms * 10) / 10},
              {"joints", r2(t.joints_ms * 10) / 10},
              {"verification", r2(t.verification_ms * 10) / 10},
              {"total", r2(t.total_ms * 10) / 10}};
}

}  // namespace

json resultToJson(const DetectionResult& r, const std::string& file) {
  json j;
  j["file"] = file;
  j["width"] = r.image_size.width;
  j["height"] = r.image_size.height;
  j["status"] = std::string(toString(r.status));
  json reasons = json::array();
  for (Reason reason : r.reasons) reasons.push_back(std::string(toString(reason)));
  j["reasons"] = reasons;
  if (!r.error_message.empty()) j["message"] = r.error_message;
  j["hand"] = r.hand == Handedness::Unknown ? json(nullptr) : json(std::string(toString(r.hand)));
  j["finger_width_px"] = r.finger_width_px > 0 ? json(r2(r.finger_width_px)) : json(nullptr);
  json fingers = json::object();
  json gaps = json::array();
  if (r.hasJoints()) {
    for (Finger f : kAllFingers) {
      const FingerResult& fr = r.fingers[idx(f)];
      fingers[std::string(toString(f))] = json{{"tip", kpt(fr.tip)},
                                               {"pip", kpt(fr.pip)},
                                               {"dip", kpt(fr.dip)},
                                               {"mcp", kpt(fr.mcp)},
                                               {"confidence", json{{"tip", r2(fr.tip.confidence)},
                                                                   {"pip", r2(fr.pip.confidence)},
                                                                   {"dip", r2(fr.dip.confidence)},
                                                                   {"mcp", r2(fr.mcp.confidence)}}},
                                               {"length_px", r2(fr.length_px)},
                                               {"width_px", r2(fr.width_px)}};
    }
    for (const Keypoint& g : r.gaps) gaps.push_back(kpt(g));
  }
  j["fingers"] = fingers;
  j["gaps"] = gaps;
  if (r.palm_radius_px > 0) {
    j["centre"] = pt(r.centre);
    j["axis_main"] =
        json::array({r2(r.axis_main.x * 1000) / 1000, r2(r.axis_main.y * 1000) / 1000});
    j["palm_centre"] = pt(r.palm_centre);
    j["palm_radius_px"] = r2(r.palm_radius_px);
    j["hand_touches_border"] = r.hand_touches_border;
  }
  j["timing_ms"] = timing(r.timing);
  return j;
}

json errorEntry(const std::string& file, const std::string& reason_code,
                const std::string& message) {
  json j;
  j["file"] = file;
  j["width"] = nullptr;
  j["height"] = nullptr;
  j["status"] = "error";
  j["reasons"] = json::array({reason_code});
  j["message"] = message;
  j["hand"] = nullptr;
  j["finger_width_px"] = nullptr;
  j["fingers"] = json::object();
  j["gaps"] = json::array();
  j["timing_ms"] = nullptr;
  return j;
}

json resultsDocument(const json& images) {
  return json{{"version", kResultJsonVersion}, {"images", images}};
}

}  // namespace fj::core
