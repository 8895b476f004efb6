#include "eval/runner.h"

#include <algorithm>
#include <map>
#include <opencv2/core/utility.hpp>
#include <set>

#include "detector/detector.h"
#include "detector/errors.h"
#include "detector/image_io.h"

namespace fj::core {
namespace {

namespace fs = std::filesystem;

bool truthy(const nlohmann::ordered_json& j, const char* key) {
  return j.is_object() && j.contains(key) && j[key].is_boolean() && j[key].get<bool>();
}

// The value of a per-image labels field as a split value: strings as they are, numbers as written,
// arrays of them joined with "+" (e.g. the annotators of an image); nullopt when the image lacks
// the field or it is null. Throws for objects, which cannot be split by.
std::optional<std::string> splitValue(const ImageLabels& lab, const std::string& name) {
  const nlohmann::ordered_json* v = nullptr;
  if (lab.extra_image.contains(name))
    v = &lab.extra_image.at(name);
  else if (lab.extra_annotation.contains(name))
    v = &lab.extra_annotation.at(name);
  if (!v || v->is_null()) return std::nullopt;
  auto scalar = [&](const nlohmann::ordered_json& x) -> std::string {
    if (x.is_string()) return x.get<std::string>();
    if (x.is_number() || x.is_boolean()) return x.dump();
    throw Error(ErrorCode::InvalidOptions, "split field " + name,
                "image " + lab.file_name + " has " +
                    (x.is_object() ? "an object" : "a nested array") +
                    " there; a split needs a string, number or boolean, or an array of them");
  };
  if (!v->is_array()) return scalar(*v);
  std::string out;
  for (const auto& x : *v) out += (out.empty() ? "" : "+") + scalar(x);
  return out.empty() ? std::string("(none)") : out;
}

void requireFolder(const fs::path& p, const std::string& what) {
  std::error_code ec;
  if (!fs::exists(p, ec))
    throw Error(ErrorCode::FileNotFound, p.string(), what + " does not exist");
  if (!fs::is_directory(p, ec))
    throw Error(ErrorCode::FileUnreadable, p.string(), what + " is not a folder");
}

void requireFile(const fs::path& p, const std::string& what) {
  std::error_code ec;
  if (!fs::exists(p, ec)) throw Error(ErrorCode::FileNotFound, p.string(), what + ": no such file");
  if (!fs::is_regular_file(p, ec))
    throw Error(ErrorCode::FileUnreadable, p.string(), what + " is not a file");
}

}  // namespace

void summariseRun(EvalRun& run) {
  SummaryOptions o;
  o.verification_enabled = run.options.verification.enabled;
  o.sequence = run.sequence;
  o.worst_count = run.config.worst_count;
  o.boxes_source = run.boxes_source;
  run.summary = summarise(run.images, o);
}

EvalRun runEvaluation(const EvalConfig& config, const EvalProgress& progress) {
  EvalRun run;
  run.config = config;

  // Every input is checked before the first image is processed.
  run.labels = CocoDataset::load(config.labels);
  const fs::path labels_dir =
      config.labels.has_parent_path() ? config.labels.parent_path() : fs::path(".");
  if (config.images_dir) {
    run.images_dir = *config.images_dir;
    requireFolder(run.images_dir, "images folder");
  } else {
    std::error_code ec;
    run.images_dir =
        fs::is_directory(labels_dir / "images", ec) ? labels_dir / "images" : labels_dir;
  }
  if (config.options_file) run.options = DetectorOptions::load(*config.options_file);
  if (!config.verify) run.options.verification.enabled = false;
  Detector detector(run.options);
  if (config.background) requireFile(*config.background, "background");
  if (config.backgrounds_dir) requireFolder(*config.backgrounds_dir, "backgrounds folder");
  std::optional<FingertipBoxes> boxes;
  if (config.boxes) {
    boxes = FingertipBoxes::load(*config.boxes);
    run.boxes_source = config.boxes->string();
  }
  std::optional<SubjectTable> subjects;
  if (config.subjects) subjects = SubjectTable::load(*config.subjects);
  if (run.labels.images.empty() && (!boxes || boxes->files.empty()))
    throw Error(ErrorCode::InvalidLabels, config.labels.string(), "lists no images to evaluate");
  run.sequence =
      config.sequence || truthy(run.labels.extra_top, "sequence") ||
      (run.labels.extra_top.contains("info") && truthy(run.labels.extra_top["info"], "sequence"));

  // The split fields' values per labelled image, read (and checked) once. Subject, hand and table
  // (parsed fields) and the images' booleans (flags) are split by anyway; any other field must
  // exist in some image or its annotation, so that a misspelt name is not a silent no-op.
  std::vector<std::map<std::string, std::string>> field_values(run.labels.images.size());
  std::set<std::string> requested;
  for (const std::string& name : config.split_by) {
    if (name == "subject_id" || name == "hand" || name == "table" || !requested.insert(name).second)
      continue;
    for (const char* parsed :
         {"id", "file_name", "width", "height", "background", "finger_width_px", "gaps",
          "fingertip_boxes", "finger_width_line", "notes", "keypoints", "absent_keypoints",
          "num_keypoints", "image_id", "category_id"})
      if (name == parsed)
        throw Error(ErrorCode::InvalidOptions, "split field " + name,
                    "the evaluation reads this field as data (points, sizes, files), it is not a "
                    "category; split by a field such as the annotators of each image");
    bool found = false, all_flags = true;
    for (std::size_t i = 0; i < run.labels.images.size(); ++i) {
      const ImageLabels& lab = run.labels.images[i];
      const auto v = splitValue(lab, name);  // throws for values that cannot split
      if (!v) continue;
      found = true;
      all_flags =
          all_flags && lab.extra_image.contains(name) && lab.extra_image.at(name).is_boolean();
      field_values[i][name] = *v;
    }
    if (!found)
      throw Error(ErrorCode::InvalidOptions, "split field " + name,
                  "no image of " + config.labels.string() + " has this field");
    if (all_flags)
      for (auto& values : field_values) values.erase(name);
  }

  // The images: the labels' first, then those only in the boxes file.
  std::set<std::string> listed;
  bool label_boxes = false;
  for (std::size_t li = 0; li < run.labels.images.size(); ++li) {
    const ImageLabels& lab = run.labels.images[li];
    ImageEval im;
    im.file = lab.file_name;
    im.in_labels = true;
    im.subject_id = lab.subject_id;
    im.hand = lab.hand;
    im.table = lab.table;
    for (auto it = lab.extra_image.begin(); it != lab.extra_image.end(); ++it)
      if (it.value().is_boolean()) im.flags[it.key()] = it.value().get<bool>();
    im.fields = std::move(field_values[li]);
    const auto flag = [&](const char* k) {
      return im.flags.count(k) ? std::optional<bool>(im.flags[k]) : std::nullopt;
    };
    im.moving = flag("motion_blur").value_or(false) || !flag("fully_inside").value_or(true) ||
                flag("moving").value_or(false);
    if (boxes) {
      const auto it = boxes->boxes.find(lab.file_name);
      if (it != boxes->boxes.end()) im.boxes = it->second;
    } else if (!lab.fingertip_boxes.empty()) {
      im.boxes = lab.fingertip_boxes;
      label_boxes = true;
    }
    listed.insert(im.file);
    run.images.push_back(std::move(im));
  }
  if (!boxes && label_boxes) run.boxes_source = "labels";
  if (boxes)
    for (const std::string& file : boxes->files) {
      if (listed.count(file)) continue;
      ImageEval im;
      im.file = file;
      im.boxes = boxes->boxes.at(file);
      run.images.push_back(std::move(im));
    }
  for (ImageEval& im : run.images)
    if (subjects)
      if (const SubjectTable::Row* row = subjects->find(im.file)) {
        if (!im.subject_id) im.subject_id = row->subject_id;
        if (!im.hand) im.hand = row->hand;
      }
  if (run.sequence)
    std::stable_sort(run.images.begin(), run.images.end(),
                     [](const ImageEval& a, const ImageEval& b) { return a.file < b.file; });

  BackgroundRules rules;
  rules.global = config.background;
  rules.labels_dir = labels_dir;
  rules.images_dir = run.images_dir;
  rules.subject_dir = config.backgrounds_dir;

  // Single-threaded, so that the stage times compare with the benchmark and between machines.
  struct ThreadsGuard {
    int previous = cv::getNumThreads();
    ThreadsGuard() { cv::setNumThreads(0); }
    ~ThreadsGuard() { cv::setNumThreads(previous); }
  } threads_guard;

  fs::path current_background;
  bool have_background = false;
  const int total = static_cast<int>(run.images.size());
  for (int i = 0; i < total; ++i) {
    ImageEval& im = run.images[i];
    const ImageLabels* lab = im.in_labels ? run.labels.find(im.file) : nullptr;
    const fs::path path = run.images_dir / im.file;
    const BackgroundChoice bg =
        chooseBackground(rules, lab ? lab->background : std::nullopt, im.subject_id);
    im.background_source = std::string(toString(bg.source));
    im.background = bg.path.string();
    cv::Mat image;
    std::error_code ec;
    if (!fs::exists(path, ec)) {
      im.missing = true;
      im.error = path.string() + ": no such file";
    } else if (!bg.error.empty()) {
      im.error = path.string() + ": " + bg.error;
    } else {
      try {
        image = loadImage(path);
        if (lab && (image.cols != lab->width || image.rows != lab->height))
          throw Error(ErrorCode::SizeMismatch, path.string(),
                      "image is " + std::to_string(image.cols) + "x" + std::to_string(image.rows) +
                          " px but the labels say " + std::to_string(lab->width) + "x" +
                          std::to_string(lab->height));
        if (bg.source == BackgroundChoice::Source::Estimated) {
          if (have_background) detector.setBackground(cv::Mat());
          have_background = false;
        } else if (!have_background || bg.path != current_background) {
          have_background = false;
          try {
            detector.setBackground(loadImage(bg.path));
          } catch (const Error& e) {
            detector.setBackground(cv::Mat());  // not the previous image's table either
            // Name the image as well: a bad background shows up once per image that uses it.
            throw Error(e.code(), path.string(), std::string("its background ") + e.what());
          }
          current_background = bg.path;
          have_background = true;
        }
      } catch (const Error& e) {
        im.error = e.what();
      }
    }
    if (im.evaluated()) {
      try {
        im.result = detector.detect(image);
      } catch (
          const std::exception& e) {  // the detector promises not to throw; record it if it does
        im.result = DetectionResult{};
        im.result.status = Status::Error;
        im.result.error_message = std::string("detector threw: ") + e.what();
      }
      if (im.result.status == Status::Error)
        im.error = path.string() + ": " + im.result.error_message;
      im.has_joints = im.result.hasJoints();
      im.accepted = isAccepted(im.result);
    }
    scoreImage(im, lab);
    if (progress) progress(i + 1, total, im.file);
  }
  summariseRun(run);
  return run;
}

}  // namespace fj::core
