#include "geometry/ros_camera_info.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <optional>

#include "detector/atomic_file.h"
#include "detector/errors.h"

namespace fj::core {
namespace {

constexpr std::array<const char*, 8> kKeys = {"image_width",          "image_height",
                                              "camera_name",          "camera_matrix",
                                              "distortion_model",     "distortion_coefficients",
                                              "rectification_matrix", "projection_matrix"};

bool isMatrixKey(const std::string& k) {
  return k == "camera_matrix" || k == "distortion_coefficients" || k == "rectification_matrix" ||
         k == "projection_matrix";
}

struct Line {
  int number = 0;
  int indent = 0;
  std::string text;  // without indentation, comment and trailing blanks
};

class Parser {
 public:
  Parser(std::string_view text, std::string subject) : subject_(std::move(subject)) { split(text); }

  RosCameraInfo parse();

 private:
  [[noreturn]] void fail(int line, const std::string& key, const std::string& why) const {
    std::string msg;
    if (line > 0) msg = "line " + std::to_string(line) + ": ";
    if (!key.empty()) msg += "key '" + key + "': ";
    throw Error(ErrorCode::InvalidCalibration, subject_, msg + why);
  }

  void split(std::string_view text);
  static std::pair<std::string, std::string> keyValue(const Line& l, bool& has_colon);
  std::string scalarString(const Line& l, const std::string& key, const std::string& raw) const;
  int parseInt(int line, const std::string& key, const std::string& raw) const;
  double parseDouble(int line, const std::string& key, const std::string& raw) const;
  std::vector<double> parseMatrix(std::size_t& i, const Line& head, const std::string& key,
                                  int& rows, int& cols);

  std::string subject_;
  std::vector<Line> lines_;
};

void Parser::split(std::string_view text) {
  int number = 0;
  bool header_allowed = true;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string raw(text.substr(pos, end - pos));
    pos = end + 1;
    ++number;
    if (!raw.empty() && raw.back() == '\r') raw.pop_back();
    // Cut a comment: '#' at the start or after a blank, outside quotes.
    char quote = 0;
    for (std::size_t k = 0; k < raw.size(); ++k) {
      const char c = raw[k];
      if (quote) {
        if (c == quote) quote = 0;
      } else if (c == '"' || c == '\'') {
        quote = c;
      } else if (c == '#' && (k == 0 || raw[k - 1] == ' ' || raw[k - 1] == '\t')) {
        raw.resize(k);
        break;
      }
    }
    while (!raw.empty() && (raw.back() == ' ' || raw.back() == '\t')) raw.pop_back();
    if (raw.empty()) {
      if (end == text.size()) break;
      continue;
    }
    std::size_t indent = 0;
    while (indent < raw.size() && raw[indent] == ' ') ++indent;
    if (raw[indent] == '\t') fail(number, "", "tabs are not allowed for indentation");
    Line l{number, static_cast<int>(indent), raw.substr(indent)};
    if (l.indent == 0 && l.text.rfind("%YAML", 0) == 0) {
      if (!header_allowed) fail(number, "", "a %YAML directive must come first");
      continue;
    }
    if (l.indent == 0 && l.text.rfind("%", 0) == 0)
      fail(number, "", "YAML directives other than %YAML are not supported");
    if (l.indent == 0 && (l.text == "---" || l.text.rfind("--- ", 0) == 0)) {
      if (!header_allowed) fail(number, "", "only one YAML document is allowed");
      header_allowed = false;
      if (l.text != "---") fail(number, "", "content after '---' is not supported");
      continue;
    }
    if (l.indent == 0 && l.text == "...") break;
    header_allowed = false;
    if (l.text[0] == '&' || l.text[0] == '*' || l.text[0] == '!' ||
        l.text.find(": &") != std::string::npos || l.text.find(": *") != std::string::npos ||
        l.text.find(": !") != std::string::npos)
      fail(number, "", "anchors, aliases and tags are not supported");
    lines_.push_back(std::move(l));
    if (end == text.size()) break;
  }
}

std::pair<std::string, std::string> Parser::keyValue(const Line& l, bool& has_colon) {
  // A key is a plain word followed by ':' and a blank or the end of the line.
  std::size_t k = 0;
  while (k < l.text.size() &&
         (std::isalnum(static_cast<unsigned char>(l.text[k])) || l.text[k] == '_'))
    ++k;
  has_colon = k > 0 && k < l.text.size() && l.text[k] == ':' &&
              (k + 1 == l.text.size() || l.text[k + 1] == ' ');
  if (!has_colon) return {"", ""};
  std::string value = l.text.substr(k + 1);
  const std::size_t first = value.find_first_not_of(' ');
  value = first == std::string::npos ? "" : value.substr(first);
  return {l.text.substr(0, k), value};
}

std::string Parser::scalarString(const Line& l, const std::string& key,
                                 const std::string& raw) const {
  if (raw.empty()) fail(l.number, key, "has no value");
  if (raw[0] == '[' || raw[0] == '{') fail(l.number, key, "must be a scalar, found a collection");
  if (raw[0] == '"') {
    std::string out;
    std::size_t k = 1;
    for (; k < raw.size() && raw[k] != '"'; ++k) {
      if (raw[k] == '\\') {
        if (++k >= raw.size()) break;
        const char e = raw[k];
        if (e == '"' || e == '\\' || e == '/')
          out += e;
        else if (e == 'n')
          out += '\n';
        else if (e == 't')
          out += '\t';
        else
          fail(l.number, key, std::string("unsupported escape \\") + e + " in a quoted string");
      } else {
        out += raw[k];
      }
    }
    if (k >= raw.size() || k + 1 != raw.size())
      fail(l.number, key, "unterminated or malformed double-quoted string");
    return out;
  }
  if (raw[0] == '\'') {
    std::string out;
    std::size_t k = 1;
    for (; k < raw.size(); ++k) {
      if (raw[k] == '\'') {
        if (k + 1 < raw.size() && raw[k + 1] == '\'') {
          out += '\'';
          ++k;
        } else {
          break;
        }
      } else {
        out += raw[k];
      }
    }
    if (k >= raw.size() || k + 1 != raw.size())
      fail(l.number, key, "unterminated or malformed single-quoted string");
    return out;
  }
  return raw;
}

int Parser::parseInt(int line, const std::string& key, const std::string& raw) const {
  int v = 0;
  const char* b = raw.data();
  const char* e = raw.data() + raw.size();
  if (b != e && *b == '+') ++b;
  const auto [ptr, ec] = std::from_chars(b, e, v);
  if (raw.empty() || ec != std::errc() || ptr != e)
    fail(line, key, "must be an integer, found '" + raw + "'");
  return v;
}

double Parser::parseDouble(int line, const std::string& key, const std::string& raw) const {
  double v = 0.0;
  const char* b = raw.data();
  const char* e = raw.data() + raw.size();
  if (b != e && *b == '+') ++b;
  const auto [ptr, ec] = std::from_chars(b, e, v);
  if (raw.empty() || ec != std::errc() || ptr != e) {
    std::string lower = raw;
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (lower.find("nan") != std::string::npos || lower.find("inf") != std::string::npos)
      fail(line, key, "contains a non-finite number ('" + raw + "')");
    fail(line, key, "'" + raw + "' is not a number");
  }
  if (!std::isfinite(v)) fail(line, key, "contains a non-finite number ('" + raw + "')");
  return v;
}

std::vector<double> Parser::parseMatrix(std::size_t& i, const Line& head, const std::string& key,
                                        int& rows, int& cols) {
  std::optional<int> r, c;
  std::optional<std::vector<double>> data;
  int data_line = head.number;
  ++i;
  int child_indent = -1;
  while (i < lines_.size() && lines_[i].indent > 0) {
    const Line& l = lines_[i];
    if (child_indent < 0) child_indent = l.indent;
    if (l.indent != child_indent) fail(l.number, key, "inconsistent indentation inside the matrix");
    bool has_colon = false;
    const auto [sub, value] = keyValue(l, has_colon);
    const std::string path = key + "." + sub;
    if (!has_colon) fail(l.number, key, "expected 'rows:', 'cols:' or 'data:'");
    if (sub == "rows" || sub == "cols") {
      auto& slot = sub == "rows" ? r : c;
      if (slot) fail(l.number, path, "appears twice");
      slot = parseInt(l.number, path, scalarString(l, path, value));
      ++i;
    } else if (sub == "data") {
      if (data) fail(l.number, path, "appears twice");
      data_line = l.number;
      std::vector<double> values;
      if (!value.empty()) {
        if (value[0] != '[') fail(l.number, path, "must be a sequence of numbers [a, b, ...]");
        // Gather the flow sequence, possibly over several deeper-indented lines.
        std::string flow = value;
        ++i;
        while (flow.find(']') == std::string::npos) {
          if (i >= lines_.size() || lines_[i].indent <= child_indent)
            fail(l.number, path, "flow sequence is not closed with ']'");
          flow += " " + lines_[i].text;
          ++i;
        }
        const std::size_t close = flow.find(']');
        if (close + 1 != flow.size()) fail(l.number, path, "unexpected text after ']'");
        if (flow.find('[', 1) != std::string::npos)
          fail(l.number, path, "nested sequences are not supported");
        const std::string inner = flow.substr(1, close - 1);
        if (inner.find_first_not_of(' ') != std::string::npos) {
          std::size_t p = 0;
          while (true) {
            const std::size_t comma = inner.find(',', p);
            std::string tok =
                inner.substr(p, comma == std::string::npos ? std::string::npos : comma - p);
            const std::size_t f = tok.find_first_not_of(' ');
            const std::size_t b = tok.find_last_not_of(' ');
            tok = f == std::string::npos ? "" : tok.substr(f, b - f + 1);
            if (tok.empty()) fail(l.number, path, "empty element in the sequence");
            values.push_back(parseDouble(l.number, path, tok));
            if (comma == std::string::npos) break;
            p = comma + 1;
          }
        }
      } else {
        // Block sequence: "- value" lines at the same or a deeper indentation.
        ++i;
        while (i < lines_.size() && lines_[i].indent >= child_indent &&
               (lines_[i].text == "-" || lines_[i].text.rfind("- ", 0) == 0)) {
          std::string tok = lines_[i].text.size() > 2 ? lines_[i].text.substr(2) : "";
          const std::size_t f = tok.find_first_not_of(' ');
          tok = f == std::string::npos ? "" : tok.substr(f);
          if (tok.empty()) fail(lines_[i].number, path, "empty element in the sequence");
          values.push_back(parseDouble(lines_[i].number, path, tok));
          ++i;
        }
        if (values.empty()) fail(l.number, path, "has no value");
      }
      data = std::move(values);
    } else {
      fail(l.number, path, "unknown key (expected rows, cols and data)");
    }
  }
  if (!r) fail(head.number, key + ".rows", "is missing");
  if (!c) fail(head.number, key + ".cols", "is missing");
  if (!data) fail(head.number, key + ".data", "is missing");
  rows = *r;
  cols = *c;
  if (rows <= 0 || cols <= 0) fail(head.number, key, "rows and cols must be positive");
  if (static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols) != data->size())
    fail(data_line, key + ".data",
         "has " + std::to_string(data->size()) +
             " numbers, rows * cols = " + std::to_string(rows * cols));
  return *data;
}

RosCameraInfo Parser::parse() {
  RosCameraInfo info;
  std::map<std::string, int> seen;  // key -> line
  std::size_t i = 0;
  while (i < lines_.size()) {
    const Line& l = lines_[i];
    if (l.indent != 0) fail(l.number, "", "unexpected indentation");
    if (l.text[0] == '-') fail(l.number, "", "the document must be a mapping, not a sequence");
    if (l.text[0] == '{') fail(l.number, "", "flow mappings are not supported");
    bool has_colon = false;
    const auto [key, value] = keyValue(l, has_colon);
    if (!has_colon) fail(l.number, "", "expected 'key: value', found '" + l.text + "'");
    if (std::find_if(kKeys.begin(), kKeys.end(), [&](const char* k) { return key == k; }) ==
        kKeys.end())
      fail(l.number, key,
           "unknown key (a ROS camera_info file has image_width, image_height, "
           "camera_name, camera_matrix, distortion_model, distortion_coefficients, "
           "rectification_matrix and projection_matrix)");
    if (seen.count(key))
      fail(l.number, key, "appears twice (first on line " + std::to_string(seen[key]) + ")");
    seen[key] = l.number;
    if (isMatrixKey(key)) {
      if (!value.empty()) {
        if (value[0] == '{')
          fail(l.number, key,
               "flow mappings are not supported: write rows, cols and data on "
               "their own indented lines");
        fail(l.number, key, "must be a mapping with rows, cols and data");
      }
      int rows = 0, cols = 0;
      const std::vector<double> data = parseMatrix(i, l, key, rows, cols);
      auto shape = [&](int er, int ec) {
        if (rows != er || cols != ec)
          fail(l.number, key,
               "must be " + std::to_string(er) + "x" + std::to_string(ec) + ", found " +
                   std::to_string(rows) + "x" + std::to_string(cols));
      };
      if (key == "camera_matrix") {
        shape(3, 3);
        std::copy(data.begin(), data.end(), info.camera_matrix.begin());
      } else if (key == "rectification_matrix") {
        shape(3, 3);
        std::copy(data.begin(), data.end(), info.rectification_matrix.begin());
      } else if (key == "projection_matrix") {
        shape(3, 4);
        std::copy(data.begin(), data.end(), info.projection_matrix.begin());
      } else {
        if (rows != 1) fail(l.number, key, "must have 1 row, found " + std::to_string(rows));
        info.distortion_coefficients = data;
      }
      continue;
    }
    const std::string s = scalarString(l, key, value);
    if (key == "image_width")
      info.image_width = parseInt(l.number, key, s);
    else if (key == "image_height")
      info.image_height = parseInt(l.number, key, s);
    else if (key == "camera_name")
      info.camera_name = s;
    else if (key == "distortion_model")
      info.distortion_model = s;
    ++i;
  }
  for (const char* k : kKeys)
    if (!seen.count(k)) fail(0, k, "is missing");
  if (info.image_width <= 0)
    fail(seen["image_width"], "image_width",
         "must be positive, is " + std::to_string(info.image_width));
  if (info.image_height <= 0)
    fail(seen["image_height"], "image_height",
         "must be positive, is " + std::to_string(info.image_height));
  if (info.distortion_model != "plumb_bob")
    fail(seen["distortion_model"], "distortion_model",
         "only plumb_bob is supported, found '" + info.distortion_model + "'");
  if (info.distortion_coefficients.size() != 5)
    fail(seen["distortion_coefficients"], "distortion_coefficients",
         "plumb_bob needs 5 coefficients (k1 k2 p1 p2 k3), found " +
             std::to_string(info.distortion_coefficients.size()));
  const auto& K = info.camera_matrix;
  if (!(K[0] > 0.0) || !(K[4] > 0.0))
    fail(seen["camera_matrix"], "camera_matrix", "focal lengths must be positive");
  return info;
}

std::string fmt(double v) {
  char buf[64];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof(buf), v);
  return ec == std::errc() ? std::string(buf, ptr) : std::string("0");
}

std::string quoteIfNeeded(const std::string& s) {
  const bool plain =
      !s.empty() &&
      std::all_of(s.begin(), s.end(),
                  [](unsigned char c) {
                    return std::isalnum(c) || c == '_' || c == '/' || c == '.' || c == '-';
                  }) &&
      !std::isdigit(static_cast<unsigned char>(s[0])) && s[0] != '-' && s[0] != '.';
  if (plain) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    if (c == '\t') {
      out += "\\t";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

template <class Range>
void writeMatrix(std::string& out, const char* key, int rows, int cols, const Range& data) {
  out += std::string(key) + ":\n  rows: " + std::to_string(rows) +
         "\n  cols: " + std::to_string(cols) + "\n  data: [";
  bool first = true;
  for (double v : data) {
    if (!first) out += ", ";
    out += fmt(v);
    first = false;
  }
  out += "]\n";
}

}  // namespace

std::string toRosYaml(const RosCameraInfo& info) {
  std::string out;
  out += "image_width: " + std::to_string(info.image_width) + "\n";
  out += "image_height: " + std::to_string(info.image_height) + "\n";
  out += "camera_name: " + quoteIfNeeded(info.camera_name) + "\n";
  writeMatrix(out, "camera_matrix", 3, 3, info.camera_matrix);
  out += "distortion_model: " + quoteIfNeeded(info.distortion_model) + "\n";
  writeMatrix(out, "distortion_coefficients", 1,
              static_cast<int>(info.distortion_coefficients.size()), info.distortion_coefficients);
  writeMatrix(out, "rectification_matrix", 3, 3, info.rectification_matrix);
  writeMatrix(out, "projection_matrix", 3, 4, info.projection_matrix);
  return out;
}

RosCameraInfo parseRosCameraInfo(std::string_view text, const std::string& subject) {
  return Parser(text, subject).parse();
}

void saveRosCameraInfo(const std::filesystem::path& path, const RosCameraInfo& info) {
  writeFileAtomically(path, toRosYaml(info));
}

RosCameraInfo loadRosCameraInfo(const std::filesystem::path& path) {
  return parseRosCameraInfo(readFile(path), path.string());
}

RosCameraInfo toRosCameraInfo(const PinholeCamera& camera, const std::string& name) {
  RosCameraInfo info;
  info.image_width = camera.image_size.width;
  info.image_height = camera.image_size.height;
  info.camera_name = name;
  info.camera_matrix = {camera.fx, 0.0, camera.cx, 0.0, camera.fy, camera.cy, 0.0, 0.0, 1.0};
  const PlumbBob& d = camera.distortion;
  info.distortion_coefficients = {d.k1, d.k2, d.p1, d.p2, d.k3};
  info.rectification_matrix = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  info.projection_matrix = {camera.fx, 0.0, camera.cx, 0.0, 0.0, camera.fy,
                            camera.cy, 0.0, 0.0,       0.0, 1.0, 0.0};
  return info;
}

PinholeCamera cameraFromRosCameraInfo(const RosCameraInfo& info, const std::string& subject) {
  const auto& K = info.camera_matrix;
  if (K[1] != 0.0 || K[3] != 0.0 || K[6] != 0.0 || K[7] != 0.0 || K[8] != 1.0)
    throw Error(ErrorCode::InvalidCalibration, subject,
                "key 'camera_matrix': must have the form [fx 0 cx; 0 fy cy; 0 0 1]");
  if (info.distortion_model != "plumb_bob" || info.distortion_coefficients.size() != 5)
    throw Error(ErrorCode::InvalidCalibration, subject,
                "key 'distortion_coefficients': plumb_bob with 5 coefficients is required");
  PinholeCamera cam;
  cam.image_size = {info.image_width, info.image_height};
  cam.fx = K[0];
  cam.fy = K[4];
  cam.cx = K[2];
  cam.cy = K[5];
  const auto& d = info.distortion_coefficients;
  cam.distortion = {d[0], d[1], d[2], d[3], d[4]};
  cam.check(subject);
  return cam;
}

}  // namespace fj::core
