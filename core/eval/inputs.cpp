#include "eval/inputs.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "detector/atomic_file.h"
#include "detector/errors.h"

namespace fj::core {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

[[noreturn]] void invalid(const std::string& subject, const std::string& what) {
  throw Error(ErrorCode::InvalidLabels, subject, what);
}

// One CSV line's fields, trimmed of spaces (and a '\r' left by Windows line ends). A field may be
// quoted ("Smith, J."; "" inside stands for one quote), as spreadsheet programs write it.
std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  auto finish = [&] {
    std::size_t b = 0, e = field.size();
    while (b < e && (field[b] == ' ' || field[b] == '\r')) ++b;
    while (e > b && (field[e - 1] == ' ' || field[e - 1] == '\r')) --e;
    out.push_back(field.substr(b, e - b));
    field.clear();
  };
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c != '"')
        field += c;
      else if (i + 1 < line.size() && line[i + 1] == '"')
        field += line[++i];
      else
        quoted = false;
    } else if (c == '"' && field.find_first_not_of(' ') == std::string::npos) {
      quoted = true;
      field.clear();
    } else if (c == ',') {
      finish();
    } else {
      field += c;
    }
  }
  finish();
  return out;
}

}  // namespace

FingertipBoxes FingertipBoxes::fromJson(const std::string& text, const std::string& subject) {
  checkNestingDepth(text, ErrorCode::InvalidLabels, subject);
  json root;
  try {
    root = json::parse(text);
  } catch (const json::parse_error& e) {
    invalid(subject, std::string("not valid JSON (") + e.what() + ")");
  }
  if (!root.is_object())
    invalid(subject, "top level must be an object {\"image file\": [[x, y, w, h], ...]}");
  FingertipBoxes out;
  for (auto it = root.begin(); it != root.end(); ++it) {
    const std::string where = "image '" + it.key() + "'";
    if (!it.value().is_array())
      invalid(subject, where + ": must be an array of [x, y, w, h] boxes");
    std::vector<cv::Rect2d> boxes;
    for (std::size_t i = 0; i < it.value().size(); ++i) {
      const json& b = it.value()[i];
      const std::string wb = where + " box " + std::to_string(i);
      if (!b.is_array() || b.size() != 4) invalid(subject, wb + ": must be [x, y, w, h]");
      double v[4];
      for (int k = 0; k < 4; ++k) {
        if (!b[k].is_number() || !std::isfinite(b[k].get<double>()))
          invalid(subject, wb + ": [x, y, w, h] must be finite numbers");
        v[k] = b[k].get<double>();
      }
      if (v[2] < 0 || v[3] < 0) invalid(subject, wb + ": width and height must not be negative");
      boxes.emplace_back(v[0], v[1], v[2], v[3]);
    }
    out.files.push_back(it.key());
    out.boxes[it.key()] = std::move(boxes);
  }
  return out;
}

FingertipBoxes FingertipBoxes::load(const fs::path& path) {
  return fromJson(readFile(path), path.string());
}

SubjectTable SubjectTable::fromCsv(const std::string& text, const std::string& subject) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line))
    invalid(subject, "empty file (expected a header with id and imageName)");
  // The byte-order mark spreadsheet programs put before a UTF-8 file's first line.
  if (line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);
  const std::vector<std::string> header = splitCsvLine(line);
  auto column = [&](const std::string& name) -> int {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return static_cast<int>(i);
    return -1;
  };
  const int c_id = column("id"), c_image = column("imageName"), c_aspect = column("aspectOfHand");
  if (c_id < 0) invalid(subject, "no column 'id' (the subject) in the header");
  if (c_image < 0) invalid(subject, "no column 'imageName' in the header");
  SubjectTable table;
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line == "\r") continue;
    const std::vector<std::string> f = splitCsvLine(line);
    if (static_cast<int>(f.size()) <= std::max(c_id, c_image))
      invalid(subject, "line " + std::to_string(line_no) + ": has " + std::to_string(f.size()) +
                           " fields, fewer than the header's columns id and imageName need");
    if (f[c_id].empty() || f[c_image].empty())
      invalid(subject, "line " + std::to_string(line_no) + ": empty id or imageName");
    Row row;
    row.subject_id = f[c_id];
    if (c_aspect >= 0 && c_aspect < static_cast<int>(f.size())) {
      if (f[c_aspect].find("left") != std::string::npos) row.hand = "left";
      if (f[c_aspect].find("right") != std::string::npos) row.hand = "right";
    }
    table.by_image[f[c_image]] = row;
  }
  return table;
}

SubjectTable SubjectTable::load(const fs::path& path) {
  return fromCsv(readFile(path), path.string());
}

const SubjectTable::Row* SubjectTable::find(const std::string& image_name) const {
  auto it = by_image.find(image_name);
  if (it == by_image.end()) it = by_image.find(fs::path(image_name).filename().string());
  return it == by_image.end() ? nullptr : &it->second;
}

BackgroundChoice chooseBackground(const BackgroundRules& rules,
                                  const std::optional<std::string>& label_field,
                                  const std::optional<std::string>& subject_id) {
  BackgroundChoice c;
  std::error_code ec;
  if (rules.global) {
    c.source = BackgroundChoice::Source::Global;
    c.path = *rules.global;
    if (!fs::is_regular_file(c.path, ec))
      c.error = "background '" + c.path.string() + "' not found";
    return c;
  }
  if (label_field && !label_field->empty()) {
    c.source = BackgroundChoice::Source::LabelField;
    const fs::path named(*label_field);
    std::vector<fs::path> tries;
    if (named.is_absolute()) {
      tries.push_back(named);
    } else {
      tries.push_back(rules.labels_dir / named);
      if (rules.images_dir != rules.labels_dir) tries.push_back(rules.images_dir / named);
    }
    for (const auto& t : tries)
      if (fs::is_regular_file(t, ec)) {
        c.path = t.lexically_normal();
        return c;
      }
    c.path = tries.front();
    c.error = "background '" + *label_field + "' not found (looked in ";
    for (std::size_t i = 0; i < tries.size(); ++i)
      c.error += (i ? " and " : "") + tries[i].lexically_normal().string();
    c.error += ")";
    return c;
  }
  if (rules.subject_dir && subject_id && !subject_id->empty()) {
    c.source = BackgroundChoice::Source::SubjectFolder;
    c.path = *rules.subject_dir / (*subject_id + ".png");
    if (!fs::is_regular_file(c.path, ec))
      c.error = "no empty-table frame for subject " + *subject_id + " (" + c.path.string() + ")";
    return c;
  }
  return c;
}

std::string_view toString(BackgroundChoice::Source s) {
  switch (s) {
    case BackgroundChoice::Source::Estimated:
      return "estimated";
    case BackgroundChoice::Source::Global:
      return "global";
    case BackgroundChoice::Source::LabelField:
      return "label_field";
    case BackgroundChoice::Source::SubjectFolder:
      return "subject_folder";
  }
  return "estimated";
}

}  // namespace fj::core
