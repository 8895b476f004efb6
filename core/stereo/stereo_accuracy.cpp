#include "stereo/stereo_accuracy.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "detector/atomic_file.h"
#include "detector/errors.h"

namespace fj::core {
namespace {

using json = nlohmann::json;

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

}  // namespace

StereoTruth loadStereoTruth(const std::filesystem::path& path) {
  const std::string text = readFile(path);
  const std::string subject = path.string();
  auto fail = [&](const std::string& where, const std::string& why) -> void {
    throw Error(ErrorCode::InvalidLabels, subject, where + ": " + why);
  };
  checkNestingDepth(text, ErrorCode::InvalidLabels, subject);
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::exception& e) {
    throw Error(ErrorCode::InvalidLabels, subject, std::string("not valid JSON: ") + e.what());
  }
  if (!doc.is_object()) fail("document", "must be an object");
  const std::filesystem::path dir = path.parent_path();
  StereoTruth truth;
  auto resolve = [&](const json& v, const std::string& where) {
    if (v.is_null()) return std::filesystem::path();
    if (!v.is_string()) fail(where, "must be a file name");
    return dir / v.get<std::string>();
  };
  if (doc.contains("calibration")) truth.calibration = resolve(doc["calibration"], "calibration");
  if (doc.contains("backgrounds") && doc["backgrounds"].is_object()) {
    truth.background_left = resolve(doc["backgrounds"].value("left", json()), "backgrounds.left");
    truth.background_right =
        resolve(doc["backgrounds"].value("right", json()), "backgrounds.right");
  }
  if (!doc.contains("pairs") || !doc["pairs"].is_array()) fail("pairs", "must be an array");
  const json& pairs = doc["pairs"];
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const std::string where = "pairs[" + std::to_string(i) + "]";
    const json& p = pairs[i];
    if (!p.is_object()) fail(where, "must be an object");
    try {
      StereoTruthPair pair;
      pair.id = p.at("id").get<int>();
      pair.left = dir / p.at("left").get<std::string>();
      pair.right = dir / p.at("right").get<std::string>();
      pair.table = p.value("table", "");
      pair.hand = p.value("hand", "");
      if (p.contains("finger_width_px")) {
        pair.finger_width_left_px = p["finger_width_px"].at("left").get<double>();
        pair.finger_width_right_px = p["finger_width_px"].at("right").get<double>();
      }
      for (const json& k : p.at("keypoints")) {
        TruthKeypoint t;
        const json& m = k.at("table_mm");
        t.table_mm = {m.at(0).get<double>(), m.at(1).get<double>(), m.at(2).get<double>()};
        const json& l = k.at("left");
        const json& r = k.at("right");
        t.left_px = {l.at(0).get<double>(), l.at(1).get<double>()};
        t.left_visibility = l.at(2).get<int>();
        t.right_px = {r.at(0).get<double>(), r.at(1).get<double>()};
        t.right_visibility = r.at(2).get<int>();
        pair.keypoints[k.at("name").get<std::string>()] = t;
      }
      truth.pairs.push_back(std::move(pair));
    } catch (const json::exception& e) {
      fail(where, std::string("missing or malformed field (") + e.what() + ")");
    }
  }
  return truth;
}

std::vector<JointAccuracy> compareWithTruth(const StereoResult& result,
                                            const StereoTruthPair& pair) {
  std::vector<JointAccuracy> out;
  for (const StereoJoint& j : result.joints) {
    if (!j.triangulated) continue;
    const auto it = pair.keypoints.find(j.name());
    if (it == pair.keypoints.end()) continue;
    const TruthKeypoint& t = it->second;
    JointAccuracy a;
    a.pair_id = pair.id;
    a.name = j.name();
    a.table = pair.table;
    a.usable = j.usable;
    a.error_vec = j.table_mm - t.table_mm;
    a.error_mm = a.error_vec.norm();
    a.left_2d_px = (j.left_raw_px - t.left_px).norm();
    a.right_2d_px = (j.right_raw_px - t.right_px).norm();
    const double wl = pair.finger_width_left_px > 0 ? pair.finger_width_left_px : 1e9;
    const double wr = pair.finger_width_right_px > 0 ? pair.finger_width_right_px : 1e9;
    a.within_half_width = a.left_2d_px <= 0.5 * wl && a.right_2d_px <= 0.5 * wr;
    out.push_back(a);
  }
  return out;
}

AccuracySummary summarise(const std::vector<JointAccuracy>& joints, int pairs,
                          int triangulated_pairs) {
  AccuracySummary s;
  s.pairs = pairs;
  s.triangulated_pairs = triangulated_pairs;
  std::vector<double> errors, errors_2d;
  for (const JointAccuracy& a : joints) {
    if (!a.usable) continue;
    if (!a.within_half_width) {
      ++s.excluded_2d;
      continue;
    }
    errors.push_back(a.error_mm);
    errors_2d.push_back(0.5 * (a.left_2d_px + a.right_2d_px));
  }
  s.joints = static_cast<int>(errors.size());
  if (errors.empty()) return s;
  s.median_mm = quantile(errors, 0.5);
  s.p90_mm = quantile(errors, 0.9);
  s.p99_mm = quantile(errors, 0.99);
  s.max_mm = *std::max_element(errors.begin(), errors.end());
  const auto count = [&](double limit) {
    return static_cast<double>(
               std::count_if(errors.begin(), errors.end(), [&](double e) { return e <= limit; })) /
           static_cast<double>(errors.size());
  };
  s.within_1mm = count(1.0);
  s.within_3mm = count(3.0);
  s.median_2d_px = quantile(errors_2d, 0.5);
  return s;
}

}  // namespace fj::core
