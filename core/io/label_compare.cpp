#include "io/label_compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>

#include "detector/atomic_file.h"
#include "detector/errors.h"
#include "detector/image_io.h"

namespace fj::core {
namespace {

using json = nlohmann::ordered_json;

double r3(double v) {
  return std::round(v * 1000.0) / 1000.0;
}

json numberOrNull(double v) {
  return std::isfinite(v) ? json(r3(v)) : json(nullptr);
}

std::string baseStem(const std::string& name) {
  return std::filesystem::path(name).stem().string();
}

void add(JointSummary& s, const PointComparison& p, const std::string& file) {
  if (p.in_a && !p.in_b) ++s.only_a;
  if (p.in_b && !p.in_a) ++s.only_b;
  if (!p.compared()) return;
  // Running means: the sums stay in mean_* until finish().
  s.mean_px += p.error_px;
  if (p.error_px > s.max_px || s.n == 0) {
    s.max_px = p.error_px;
    s.worst_image = file;
  }
  ++s.n;
  if (std::isfinite(p.error_fw)) {
    s.mean_fw += p.error_fw;
    s.max_fw = std::max(s.max_fw, p.error_fw);
    ++s.n_fw;
  }
}

void finish(JointSummary& s) {
  if (s.n > 0) s.mean_px /= s.n;
  if (s.n_fw > 0) s.mean_fw /= s.n_fw;
}

json summaryJson(const JointSummary& s) {
  json j;
  j["n"] = s.n;
  j["mean_px"] = s.n ? json(r3(s.mean_px)) : json(nullptr);
  j["max_px"] = s.n ? json(r3(s.max_px)) : json(nullptr);
  j["n_fw"] = s.n_fw;
  j["mean_fw"] = s.n_fw ? json(r3(s.mean_fw)) : json(nullptr);
  j["max_fw"] = s.n_fw ? json(r3(s.max_fw)) : json(nullptr);
  j["only_a"] = s.only_a;
  j["only_b"] = s.only_b;
  j["worst_image"] = s.n ? json(s.worst_image) : json(nullptr);
  return j;
}

std::optional<cv::Point2d> pointOrNull(const json& v, const std::string& subject,
                                       const std::string& where) {
  if (v.is_null()) return std::nullopt;
  if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
    throw Error(ErrorCode::InvalidLabels, subject, where + ": must be [x, y] or null");
  const cv::Point2d p(v[0].get<double>(), v[1].get<double>());
  // Image pixels: no image the detector reads is larger than kMaxImageSide.
  const double limit = 2.0 * kMaxImageSide;
  if (!(std::abs(p.x) <= limit && std::abs(p.y) <= limit))
    throw Error(ErrorCode::InvalidLabels, subject,
                where + ": [x, y] must be pixel coordinates within +-" +
                    std::to_string(static_cast<int>(limit)));
  return p;
}

CocoDataset fromDetectionDocument(const json& root, const std::string& subject) {
  if (!root["version"].is_number_integer() || root["version"].get<long long>() != 1)
    throw Error(ErrorCode::InvalidLabels, subject,
                "detect JSON version " + root["version"].dump() + " is not supported (1 is)");
  CocoDataset ds;
  std::set<std::string> names;
  long long id = 1;
  for (std::size_t i = 0; i < root["images"].size(); ++i) {
    const json& e = root["images"][i];
    const std::string where = "images[" + std::to_string(i) + "]";
    if (!e.is_object() || !e.contains("file") || !e["file"].is_string())
      throw Error(ErrorCode::InvalidLabels, subject, where + ": missing 'file'");
    ImageLabels lab;
    lab.id = id++;
    lab.file_name = std::filesystem::path(e["file"].get<std::string>()).filename().string();
    if (!names.insert(lab.file_name).second)
      throw Error(ErrorCode::InvalidLabels, subject,
                  where + ": image '" + lab.file_name + "' is listed twice");
    lab.width = e.contains("width") && e["width"].is_number_integer() ? e["width"].get<int>() : 0;
    lab.height =
        e.contains("height") && e["height"].is_number_integer() ? e["height"].get<int>() : 0;
    if (e.contains("finger_width_px") && e["finger_width_px"].is_number() &&
        e["finger_width_px"].get<double>() > 0)
      lab.finger_width_px = e["finger_width_px"].get<double>();
    if (e.contains("hand") && e["hand"].is_string()) lab.hand = e["hand"].get<std::string>();
    if (e.contains("fingers") && !e["fingers"].is_object())
      throw Error(ErrorCode::InvalidLabels, subject, where + ": 'fingers' must be an object");
    if (e.contains("fingers")) {
      for (Finger f : kAllFingers) {
        const std::string fname(toString(f));
        if (!e["fingers"].contains(fname)) continue;
        const json& fj = e["fingers"][fname];
        if (!fj.is_object())
          throw Error(ErrorCode::InvalidLabels, subject,
                      where + ": fingers." + fname + " must be an object");
        for (auto [kind, key] :
             {std::pair{JointKind::Tip, "tip"}, std::pair{JointKind::Dip, "dip"},
              std::pair{JointKind::Pip, "pip"}, std::pair{JointKind::Mcp, "mcp"}}) {
          const int k = keypointIndex(f, kind);
          if (k < 0 || !fj.contains(key)) continue;
          const auto p = pointOrNull(fj[key], subject, where + " " + fname + "." + key);
          if (!p) continue;
          lab.keypoints[k].pos = *p;
          lab.keypoints[k].visibility = 2;
        }
      }
    }
    lab.has_annotation = lab.labelledCount() > 0;
    ds.images.push_back(std::move(lab));
  }
  return ds;
}

}  // namespace

int ImageComparison::comparedCount() const {
  return static_cast<int>(std::count_if(points.begin(), points.end(),
                                        [](const PointComparison& p) { return p.compared(); }));
}

double ImageComparison::meanErrorPx() const {
  double sum = 0.0;
  int n = 0;
  for (const auto& p : points)
    if (p.compared()) sum += p.error_px, ++n;
  return n ? sum / n : std::numeric_limits<double>::quiet_NaN();
}

double ImageComparison::maxErrorPx() const {
  double m = std::numeric_limits<double>::quiet_NaN();
  for (const auto& p : points)
    if (p.compared() && !(p.error_px <= m)) m = p.error_px;
  return m;
}

ImageComparison compareImages(const ImageLabels& a, const ImageLabels& b) {
  ImageComparison c;
  c.file_name = a.file_name;
  if (a.finger_width_px && *a.finger_width_px > 0)
    c.finger_width_px = *a.finger_width_px;
  else if (b.finger_width_px && *b.finger_width_px > 0)
    c.finger_width_px = *b.finger_width_px;
  for (int k = 0; k < kHandKeypointCount; ++k) {
    PointComparison& p = c.points[k];
    p.in_a = a.keypoints[k].labelled();
    p.in_b = b.keypoints[k].labelled();
    p.a = a.keypoints[k].pos;
    p.b = b.keypoints[k].pos;
    if (p.compared()) {
      p.error_px = cv::norm(p.a - p.b);
      if (c.finger_width_px > 0) p.error_fw = p.error_px / c.finger_width_px;
    }
  }
  return c;
}

LabelComparison compareLabels(const CocoDataset& a, const CocoDataset& b) {
  LabelComparison out;
  std::map<std::string, const ImageLabels*> b_exact;
  std::map<std::string, std::vector<const ImageLabels*>> b_stem;
  for (const auto& im : b.images) {
    b_exact[im.file_name] = &im;
    b_stem[baseStem(im.file_name)].push_back(&im);
  }
  std::map<const ImageLabels*, bool> used;
  for (const auto& im : a.images) {
    const ImageLabels* other = nullptr;
    if (auto it = b_exact.find(im.file_name); it != b_exact.end()) {
      other = it->second;
    } else if (auto st = b_stem.find(baseStem(im.file_name));
               st != b_stem.end() && st->second.size() == 1) {
      other = st->second.front();
    }
    if (!other || used[other]) {
      out.only_in_a.push_back(im.file_name);
      continue;
    }
    used[other] = true;
    out.images.push_back(compareImages(im, *other));
  }
  for (const auto& im : b.images)
    if (!used[&im]) out.only_in_b.push_back(im.file_name);

  for (const auto& ic : out.images)
    for (int k = 0; k < kHandKeypointCount; ++k) {
      add(out.joints[k], ic.points[k], ic.file_name);
      add(out.overall, ic.points[k], ic.file_name);
    }
  for (auto& j : out.joints) finish(j);
  finish(out.overall);
  return out;
}

ImageLabels labelsFromDetection(const DetectionResult& result, const ImageLabels& like) {
  ImageLabels lab = like;
  lab.keypoints = {};
  lab.absent = {};
  if (result.hasJoints()) {
    for (Finger f : kAllFingers) {
      const FingerResult& fr = result.fingers[idx(f)];
      for (JointKind kind : {JointKind::Tip, JointKind::Dip, JointKind::Pip, JointKind::Mcp}) {
        const int k = keypointIndex(f, kind);
        const Keypoint& kp = fr.joint(kind);
        if (k < 0 || !kp.valid) continue;
        lab.keypoints[k].pos = {kp.pos.x, kp.pos.y};
        lab.keypoints[k].visibility = 2;
      }
    }
  }
  if (!lab.finger_width_px && result.finger_width_px > 0)
    lab.finger_width_px = result.finger_width_px;
  return lab;
}

bool isDetectionDocument(const json& root) {
  if (!root.is_object() || !root.contains("images") || !root["images"].is_array()) return false;
  if (root.contains("annotations") || root.contains("categories")) return false;
  if (!root.contains("version")) return false;
  for (const auto& e : root["images"])
    if (!e.is_object() || !e.contains("file")) return false;
  return true;
}

CocoDataset loadLabelsOrDetections(const std::string& path) {
  const std::string content = readFile(path);
  checkNestingDepth(content, ErrorCode::InvalidLabels, path);
  json root;
  try {
    root = json::parse(content);
  } catch (const json::parse_error& e) {
    throw Error(ErrorCode::InvalidLabels, path, std::string("not valid JSON (") + e.what() + ")");
  }
  if (isDetectionDocument(root)) return fromDetectionDocument(root, path);
  return CocoDataset::fromJson(content, path);
}

json comparisonToJson(const LabelComparison& c, const std::string& a_name,
                      const std::string& b_name) {
  json j;
  j["a"] = a_name;
  j["b"] = b_name;
  j["images_compared"] = c.images.size();
  j["only_in_a"] = c.only_in_a;
  j["only_in_b"] = c.only_in_b;
  json joints = json::array();
  for (int k = 0; k < kHandKeypointCount; ++k) {
    if (c.joints[k].empty()) continue;
    json row;
    row["name"] = std::string(keypointName(k));
    const json summary = summaryJson(c.joints[k]);
    for (auto it = summary.begin(); it != summary.end(); ++it) row[it.key()] = it.value();
    joints.push_back(row);
  }
  j["joints"] = joints;
  j["overall"] = summaryJson(c.overall);
  json images = json::array();
  for (const auto& ic : c.images) {
    json im;
    im["file_name"] = ic.file_name;
    im["finger_width_px"] = ic.finger_width_px > 0 ? json(r3(ic.finger_width_px)) : json(nullptr);
    json pts = json::object();
    for (int k = 0; k < kHandKeypointCount; ++k) {
      const auto& p = ic.points[k];
      if (!p.in_a && !p.in_b) continue;
      pts[std::string(keypointName(k))] = json{{"error_px", numberOrNull(p.error_px)},
                                               {"error_fw", numberOrNull(p.error_fw)},
                                               {"in_a", p.in_a},
                                               {"in_b", p.in_b}};
    }
    im["points"] = pts;
    images.push_back(im);
  }
  j["images"] = images;
  return j;
}

std::string comparisonTable(const LabelComparison& c) {
  std::string out;
  char line[160];
  std::snprintf(line, sizeof line, "%-12s %5s %8s %8s %8s %8s %7s %7s\n", "joint", "n", "mean px",
                "max px", "mean FW", "max FW", "only A", "only B");
  out += line;
  auto row = [&](const std::string& name, const JointSummary& s) {
    auto num = [](bool ok, double v) {
      char b[32];
      if (ok)
        std::snprintf(b, sizeof b, "%8.2f", v);
      else
        std::snprintf(b, sizeof b, "%8s", "-");
      return std::string(b);
    };
    auto fw = [](bool ok, double v) {
      char b[32];
      if (ok)
        std::snprintf(b, sizeof b, "%8.3f", v);
      else
        std::snprintf(b, sizeof b, "%8s", "-");
      return std::string(b);
    };
    std::snprintf(line, sizeof line, "%-12s %5d %s %s %s %s %7d %7d\n", name.c_str(), s.n,
                  num(s.n > 0, s.mean_px).c_str(), num(s.n > 0, s.max_px).c_str(),
                  fw(s.n_fw > 0, s.mean_fw).c_str(), fw(s.n_fw > 0, s.max_fw).c_str(), s.only_a,
                  s.only_b);
    out += line;
  };
  for (int k = 0; k < kHandKeypointCount; ++k)
    if (!c.joints[k].empty()) row(std::string(keypointName(k)), c.joints[k]);
  out += std::string(12 + 1 + 5 + 4 * 9 + 2 * 8, '-') + "\n";
  row("all", c.overall);
  return out;
}

}  // namespace fj::core
