#include "io/coco.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "detector/atomic_file.h"
#include "detector/errors.h"
#include "detector/image_io.h"
#include "io/json_text.h"

namespace fj::core {
namespace {

using json = nlohmann::ordered_json;

// An id the file can hold as a signed 64-bit integer (a larger unsigned one would wrap round).
bool fitsId(const json& v) {
  if (v.is_number_unsigned())
    return v.get<unsigned long long>() <=
           static_cast<unsigned long long>(std::numeric_limits<long long>::max());
  return v.is_number_integer();
}

constexpr std::array<std::string_view, kHandKeypointCount> kNames = {
    "wrist",     "thumb_cmc", "thumb_mcp",  "thumb_ip",   "thumb_tip",  "index_mcp",  "index_pip",
    "index_dip", "index_tip", "middle_mcp", "middle_pip", "middle_dip", "middle_tip", "ring_mcp",
    "ring_pip",  "ring_dip",  "ring_tip",   "little_mcp", "little_pip", "little_dip", "little_tip"};

constexpr std::array<std::string_view, kGapCount> kGapNames = {"thumb_index", "index_middle",
                                                               "middle_ring", "ring_little"};

const std::set<std::string> kKnownImageFields = {
    "id",      "file_name",        "width",           "height", "subject_id",      "hand",
    "table",   "background",       "finger_width_px", "gaps",   "fingertip_boxes", "notes",
    "flagged", "finger_width_line"};
const std::set<std::string> kComputedAnnotationFields = {
    "id",   "image_id", "category_id", "keypoints",       "num_keypoints",
    "bbox", "area",     "iscrowd",     "absent_keypoints"};

[[noreturn]] void invalid(const std::string& subject, const std::string& where,
                          const std::string& what) {
  throw Error(ErrorCode::InvalidLabels, subject, where + ": " + what);
}

double number(const json& v, const std::string& subject, const std::string& where) {
  if (!v.is_number()) invalid(subject, where, "must be a number");
  const double d = v.get<double>();
  if (!std::isfinite(d)) invalid(subject, where, "must be finite");
  return d;
}

std::string text(const json& v, const std::string& subject, const std::string& where) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  invalid(subject, where, "must be a string");
}

LabelledPoint point(const json& v, const std::string& subject, const std::string& where) {
  if (!v.is_array() || v.size() != 3) invalid(subject, where, "must be [x, y, visibility]");
  LabelledPoint p;
  p.pos = {number(v[0], subject, where + "[0]"), number(v[1], subject, where + "[1]")};
  const double vis = number(v[2], subject, where + "[2]");
  if (vis != 0 && vis != 1 && vis != 2) invalid(subject, where, "visibility must be 0, 1 or 2");
  p.visibility = static_cast<int>(vis);
  return p;
}

json pointJson(const LabelledPoint& p) {
  return json::array({p.pos.x, p.pos.y, p.visibility});
}

}  // namespace

std::string_view keypointName(int index) {
  return index >= 0 && index < kHandKeypointCount ? kNames[index] : std::string_view{};
}

std::optional<int> keypointIndex(std::string_view name) {
  for (int i = 0; i < kHandKeypointCount; ++i)
    if (kNames[i] == name) return i;
  return std::nullopt;
}

int keypointIndex(Finger finger, JointKind kind) {
  if (finger == Finger::Thumb) {
    switch (kind) {
      case JointKind::Mcp:
        return 2;
      case JointKind::Pip:
        return 3;
      case JointKind::Tip:
        return 4;
      case JointKind::Dip:
        return -1;
    }
  }
  const int base = 5 + 4 * (idx(finger) - 1);
  switch (kind) {
    case JointKind::Mcp:
      return base;
    case JointKind::Pip:
      return base + 1;
    case JointKind::Dip:
      return base + 2;
    case JointKind::Tip:
      return base + 3;
  }
  return -1;
}

const std::vector<std::pair<int, int>>& handSkeleton() {
  static const std::vector<std::pair<int, int>> s = {
      {0, 1},  {1, 2},   {2, 3},   {3, 4},   {0, 5},  {5, 6},   {6, 7},   {7, 8},
      {0, 9},  {9, 10},  {10, 11}, {11, 12}, {0, 13}, {13, 14}, {14, 15}, {15, 16},
      {0, 17}, {17, 18}, {18, 19}, {19, 20}, {5, 9},  {9, 13},  {13, 17}};
  return s;
}

int ImageLabels::labelledCount() const {
  return static_cast<int>(std::count_if(keypoints.begin(), keypoints.end(),
                                        [](const LabelledPoint& p) { return p.labelled(); }));
}

int ImageLabels::absentCount() const {
  return static_cast<int>(std::count(absent.begin(), absent.end(), true));
}

CocoDataset CocoDataset::fromJson(const std::string& content, const std::string& subject) {
  checkNestingDepth(content, ErrorCode::InvalidLabels, subject);
  json root;
  try {
    root = json::parse(content);
  } catch (const json::parse_error& e) {
    throw Error(ErrorCode::InvalidLabels, subject,
                std::string("not valid JSON (") + e.what() + ")");
  }
  if (!root.is_object()) invalid(subject, "top level", "must be a JSON object");
  if (!root.contains("images") || !root["images"].is_array())
    invalid(subject, "top level", "missing the 'images' array (not a COCO file?)");

  CocoDataset ds;
  for (auto it = root.begin(); it != root.end(); ++it)
    if (it.key() != "images" && it.key() != "annotations" && it.key() != "categories")
      ds.extra_top[it.key()] = it.value();

  // Category: the hand, with its keypoint names mapped onto the 21-point layout by name.
  std::vector<int> map_to_layout;  // category keypoint index -> layout index
  long long category_id = 1;
  if (root.contains("categories")) {
    const json& cats = root["categories"];
    if (!cats.is_array()) invalid(subject, "categories", "must be an array");
    const json* hand = nullptr;
    for (const auto& c : cats)
      if (c.is_object() && c.contains("keypoints")) {
        if (hand)
          invalid(subject, "categories",
                  "more than one keypoint category; one hand category is supported");
        hand = &c;
      }
    if (hand) {
      ds.category = *hand;
      if (hand->contains("id"))
        category_id = static_cast<long long>(number((*hand)["id"], subject, "categories[].id"));
      const json& names = (*hand)["keypoints"];
      if (!names.is_array())
        invalid(subject, "categories[].keypoints", "must be an array of names");
      std::set<int> seen;
      for (std::size_t i = 0; i < names.size(); ++i) {
        const std::string n = text(names[i], subject, "categories[].keypoints");
        const auto k = keypointIndex(n);
        if (!k)
          invalid(subject, "categories[].keypoints",
                  "unknown keypoint '" + n + "' (expected the 21-point hand layout)");
        if (!seen.insert(*k).second)
          invalid(subject, "categories[].keypoints", "keypoint '" + n + "' appears twice");
        map_to_layout.push_back(*k);
      }
    }
  }
  if (map_to_layout.empty())
    for (int i = 0; i < kHandKeypointCount; ++i) map_to_layout.push_back(i);

  std::map<long long, std::size_t> by_id;
  std::set<std::string> names;
  for (std::size_t i = 0; i < root["images"].size(); ++i) {
    const json& im = root["images"][i];
    const std::string where = "images[" + std::to_string(i) + "]";
    if (!im.is_object()) invalid(subject, where, "must be an object");
    ImageLabels lab;
    if (!im.contains("id")) invalid(subject, where, "missing 'id'");
    if (!fitsId(im["id"])) invalid(subject, where + ".id", "must be an integer of 63 bits");
    lab.id = im["id"].get<long long>();
    if (!im.contains("file_name")) invalid(subject, where, "missing 'file_name'");
    lab.file_name = text(im["file_name"], subject, where + ".file_name");
    const std::string img = "image '" + lab.file_name + "'";
    for (const char* key : {"width", "height"}) {
      if (!im.contains(key)) invalid(subject, img, std::string("missing '") + key + "'");
      if (!im[key].is_number_integer() || im[key].get<long long>() <= 0 ||
          im[key].get<long long>() > kMaxImageSide)
        invalid(subject, img + " " + key,
                "must be a positive integer of at most " + std::to_string(kMaxImageSide) + " px");
    }
    lab.width = im["width"].get<int>();
    lab.height = im["height"].get<int>();
    if (by_id.count(lab.id))
      invalid(subject, img, "id " + std::to_string(lab.id) + " is used twice");
    if (!names.insert(lab.file_name).second) invalid(subject, img, "listed twice");
    if (im.contains("subject_id") && !im["subject_id"].is_null())
      lab.subject_id = text(im["subject_id"], subject, img + " subject_id");
    if (im.contains("hand") && !im["hand"].is_null()) {
      lab.hand = text(im["hand"], subject, img + " hand");
      if (*lab.hand != "left" && *lab.hand != "right")
        invalid(subject, img + " hand", "must be \"left\" or \"right\"");
    }
    if (im.contains("table") && !im["table"].is_null())
      lab.table = text(im["table"], subject, img + " table");
    if (im.contains("background") && !im["background"].is_null())
      lab.background = text(im["background"], subject, img + " background");
    if (im.contains("finger_width_px") && !im["finger_width_px"].is_null()) {
      lab.finger_width_px = number(im["finger_width_px"], subject, img + " finger_width_px");
      if (*lab.finger_width_px <= 0) invalid(subject, img + " finger_width_px", "must be positive");
    }
    if (im.contains("gaps") && !im["gaps"].is_null()) {
      const json& g = im["gaps"];
      if (!g.is_object()) invalid(subject, img + " gaps", "must be an object");
      for (auto it = g.begin(); it != g.end(); ++it) {
        const auto pos = std::find(kGapNames.begin(), kGapNames.end(), it.key());
        if (pos == kGapNames.end())
          invalid(subject, img + " gaps", "unknown gap '" + it.key() + "'");
        lab.gaps[pos - kGapNames.begin()] = point(it.value(), subject, img + " gaps." + it.key());
      }
    }
    if (im.contains("fingertip_boxes") && !im["fingertip_boxes"].is_null()) {
      const json& b = im["fingertip_boxes"];
      if (!b.is_array())
        invalid(subject, img + " fingertip_boxes", "must be an array of [x, y, w, h]");
      for (const auto& box : b) {
        if (!box.is_array() || box.size() != 4)
          invalid(subject, img + " fingertip_boxes", "each box must be [x, y, w, h]");
        const std::string w = img + " fingertip_boxes";
        lab.fingertip_boxes.emplace_back(number(box[0], subject, w), number(box[1], subject, w),
                                         number(box[2], subject, w), number(box[3], subject, w));
      }
    }
    if (im.contains("notes") && !im["notes"].is_null())
      lab.notes = text(im["notes"], subject, img + " notes");
    if (im.contains("flagged") && !im["flagged"].is_null()) {
      if (!im["flagged"].is_boolean()) invalid(subject, img + " flagged", "must be true or false");
      lab.flagged = im["flagged"].get<bool>();
    }
    if (im.contains("finger_width_line") && !im["finger_width_line"].is_null()) {
      const json& l = im["finger_width_line"];
      const std::string w = img + " finger_width_line";
      if (!l.is_array() || l.size() != 2 || !l[0].is_array() || l[0].size() != 2 ||
          !l[1].is_array() || l[1].size() != 2)
        invalid(subject, w, "must be [[x, y], [x, y]]");
      lab.finger_width_line = std::array<cv::Point2d, 2>{
          cv::Point2d(number(l[0][0], subject, w), number(l[0][1], subject, w)),
          cv::Point2d(number(l[1][0], subject, w), number(l[1][1], subject, w))};
    }
    for (auto it = im.begin(); it != im.end(); ++it)
      if (!kKnownImageFields.count(it.key())) lab.extra_image[it.key()] = it.value();
    by_id[lab.id] = ds.images.size();
    ds.images.push_back(std::move(lab));
  }

  if (root.contains("annotations")) {
    const json& anns = root["annotations"];
    if (!anns.is_array()) invalid(subject, "annotations", "must be an array");
    for (std::size_t i = 0; i < anns.size(); ++i) {
      const json& a = anns[i];
      const std::string where = "annotations[" + std::to_string(i) + "]";
      if (!a.is_object()) invalid(subject, where, "must be an object");
      if (!a.contains("image_id") || !fitsId(a["image_id"]))
        invalid(subject, where, "missing integer 'image_id'");
      const auto found = by_id.find(a["image_id"].get<long long>());
      if (found == by_id.end())
        invalid(subject, where,
                "image_id " + std::to_string(a["image_id"].get<long long>()) + " names no image");
      ImageLabels& lab = ds.images[found->second];
      const std::string img = "image '" + lab.file_name + "'";
      if (lab.has_annotation)
        invalid(subject, img, "has more than one annotation; one hand per image is supported");
      if (a.contains("category_id") && !fitsId(a["category_id"]))
        invalid(subject, img, "annotation category_id must be an integer");
      if (a.contains("category_id") && a["category_id"].get<long long>() != category_id)
        invalid(subject, img,
                "annotation category_id " + a["category_id"].dump() + " is not the hand category");
      if (!a.contains("keypoints") || !a["keypoints"].is_array())
        invalid(subject, img, "annotation has no 'keypoints' array");
      const json& kp = a["keypoints"];
      if (kp.size() != 3 * map_to_layout.size())
        invalid(subject, img + " keypoints",
                "has " + std::to_string(kp.size()) + " numbers, expected " +
                    std::to_string(3 * map_to_layout.size()) + " (x, y, v per keypoint)");
      for (std::size_t k = 0; k < map_to_layout.size(); ++k) {
        const std::string name(keypointName(map_to_layout[k]));
        const std::string w = img + " keypoint " + name;
        LabelledPoint p;
        p.pos = {number(kp[3 * k], subject, w + " x"), number(kp[3 * k + 1], subject, w + " y")};
        const double v = number(kp[3 * k + 2], subject, w + " visibility");
        if (v != 0 && v != 1 && v != 2) invalid(subject, w, "visibility must be 0, 1 or 2");
        p.visibility = static_cast<int>(v);
        if (p.labelled() &&
            (p.pos.x < -1.0 || p.pos.y < -1.0 || p.pos.x > lab.width || p.pos.y > lab.height))
          invalid(subject, w,
                  "lies outside the " + std::to_string(lab.width) + "x" +
                      std::to_string(lab.height) + " image");
        lab.keypoints[map_to_layout[k]] = p;
      }
      if (a.contains("absent_keypoints") && !a["absent_keypoints"].is_null()) {
        const json& absent_names = a["absent_keypoints"];
        if (!absent_names.is_array())
          invalid(subject, img + " absent_keypoints", "must be an array of keypoint names");
        for (const auto& n : absent_names) {
          const std::string name = text(n, subject, img + " absent_keypoints");
          const auto k = keypointIndex(name);
          if (!k) invalid(subject, img + " absent_keypoints", "unknown keypoint '" + name + "'");
          if (lab.keypoints[*k].labelled())
            invalid(subject, img + " keypoint " + name, "is labelled and also listed as absent");
          lab.absent[*k] = true;
        }
      }
      for (auto it = a.begin(); it != a.end(); ++it)
        if (!kComputedAnnotationFields.count(it.key())) lab.extra_annotation[it.key()] = it.value();
      if (a.contains("id") && a["id"].is_number_integer())
        lab.annotation_id = a["id"].get<long long>();
      lab.has_annotation = true;
    }
  }
  return ds;
}

CocoDataset CocoDataset::load(const std::filesystem::path& path) {
  return fromJson(readFile(path), path.string());
}

std::string CocoDataset::toJson() const {
  // COCO tools (Datumaro/CVAT among them) refuse files without "info" and "licenses".
  json root;
  root["info"] = extra_top.contains("info") ? extra_top["info"] : json::object();
  root["licenses"] = extra_top.contains("licenses") ? extra_top["licenses"] : json::array();
  for (auto it = extra_top.begin(); it != extra_top.end(); ++it)
    if (it.key() != "info" && it.key() != "licenses") root[it.key()] = it.value();
  json imgs = json::array(), anns = json::array();
  long long next_ann_id = 1;
  for (const auto& im : images)
    if (im.annotation_id) next_ann_id = std::max(next_ann_id, *im.annotation_id + 1);
  for (const auto& im : images) {
    json j;
    j["id"] = im.id;
    j["file_name"] = im.file_name;
    j["width"] = im.width;
    j["height"] = im.height;
    if (im.subject_id) j["subject_id"] = *im.subject_id;
    if (im.hand) j["hand"] = *im.hand;
    if (im.table) j["table"] = *im.table;
    if (im.background) j["background"] = *im.background;
    if (im.finger_width_px) j["finger_width_px"] = *im.finger_width_px;
    if (std::any_of(im.gaps.begin(), im.gaps.end(),
                    [](const LabelledPoint& p) { return p.labelled(); })) {
      json g = json::object();
      for (int k = 0; k < kGapCount; ++k) g[std::string(kGapNames[k])] = pointJson(im.gaps[k]);
      j["gaps"] = g;
    }
    if (!im.fingertip_boxes.empty()) {
      json b = json::array();
      for (const auto& r : im.fingertip_boxes)
        b.push_back(json::array({r.x, r.y, r.width, r.height}));
      j["fingertip_boxes"] = b;
    }
    if (im.notes) j["notes"] = *im.notes;
    if (im.flagged) j["flagged"] = true;
    if (im.finger_width_line) {
      const auto& l = *im.finger_width_line;
      j["finger_width_line"] =
          json::array({json::array({l[0].x, l[0].y}), json::array({l[1].x, l[1].y})});
    }
    for (auto it = im.extra_image.begin(); it != im.extra_image.end(); ++it)
      j[it.key()] = it.value();
    imgs.push_back(j);

    if (!im.has_annotation && im.labelledCount() == 0 && im.absentCount() == 0) continue;
    json a;
    const long long ann_id = im.annotation_id ? *im.annotation_id : next_ann_id++;
    a["id"] = ann_id;
    a["image_id"] = im.id;
    a["category_id"] = category.contains("id") ? category["id"] : json(1);
    json kp = json::array();
    double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
    for (const auto& p : im.keypoints) {
      kp.push_back(p.labelled() ? p.pos.x : 0.0);
      kp.push_back(p.labelled() ? p.pos.y : 0.0);
      kp.push_back(p.visibility);
      if (p.labelled())
        x0 = std::min(x0, p.pos.x), y0 = std::min(y0, p.pos.y), x1 = std::max(x1, p.pos.x),
        y1 = std::max(y1, p.pos.y);
    }
    a["keypoints"] = kp;
    a["num_keypoints"] = im.labelledCount();
    if (x1 >= x0) {
      a["bbox"] = json::array({x0, y0, x1 - x0, y1 - y0});
      a["area"] = (x1 - x0) * (y1 - y0);
    } else {  // COCO evaluation reads bbox and area of every annotation
      a["bbox"] = json::array({0.0, 0.0, 0.0, 0.0});
      a["area"] = 0.0;
    }
    a["iscrowd"] = 0;
    json absent_names = json::array();
    for (int k = 0; k < kHandKeypointCount; ++k)
      if (im.absent[k] && !im.keypoints[k].labelled())
        absent_names.push_back(std::string(kNames[k]));
    if (!absent_names.empty()) a["absent_keypoints"] = absent_names;
    for (auto it = im.extra_annotation.begin(); it != im.extra_annotation.end(); ++it)
      a[it.key()] = it.value();
    anns.push_back(a);
  }
  root["images"] = imgs;
  root["annotations"] = anns;
  json cat = category.empty() ? json::object() : category;
  if (!cat.contains("id")) cat["id"] = 1;
  if (!cat.contains("name")) cat["name"] = "hand";
  if (!cat.contains("supercategory")) cat["supercategory"] = "hand";  // read as cat[...] by many
  json kn = json::array();
  for (auto n : kNames) kn.push_back(std::string(n));
  cat["keypoints"] = kn;
  // Always the layout's own skeleton: the keypoints were rewritten in the layout's order, so a
  // skeleton read from the file may index another order. COCO numbers skeleton keypoints from 1.
  json sk = json::array();
  for (const auto& [a, b] : handSkeleton()) sk.push_back(json::array({a + 1, b + 1}));
  cat["skeleton"] = sk;
  root["categories"] = json::array({cat});
  return jsonText(root, 2) + "\n";
}

void CocoDataset::save(const std::filesystem::path& path) const {
  writeFileAtomically(path, toJson());
}

ImageLabels* CocoDataset::find(std::string_view file_name) {
  for (auto& im : images)
    if (im.file_name == file_name) return &im;
  return nullptr;
}

const ImageLabels* CocoDataset::find(std::string_view file_name) const {
  for (const auto& im : images)
    if (im.file_name == file_name) return &im;
  return nullptr;
}

}  // namespace fj::core
