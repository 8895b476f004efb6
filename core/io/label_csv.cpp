#include "io/label_csv.h"

#include <cstdio>

namespace fj::core {
namespace {

std::string field(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) {
    if (c == '"') q += '"';
    q += c;
  }
  return q + "\"";
}

std::string number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", v);
  std::string s(b);
  while (!s.empty() && s.back() == '0') s.pop_back();  // 12.500 -> 12.5, 12.000 -> 12
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

}  // namespace

std::string labelsToCsv(const CocoDataset& dataset) {
  std::string out =
      "file_name,image_id,subject_id,hand,table,keypoint,x,y,visibility,state,finger_width_px,"
      "flagged\n";
  for (const ImageLabels& im : dataset.images) {
    const std::string prefix = field(im.file_name) + "," + std::to_string(im.id) + "," +
                               field(im.subject_id.value_or("")) + "," +
                               field(im.hand.value_or("")) + "," + field(im.table.value_or("")) +
                               ",";
    const std::string fw = im.finger_width_px ? number(*im.finger_width_px) : std::string();
    for (int k = 0; k < kHandKeypointCount; ++k) {
      const LabelledPoint& p = im.keypoints[k];
      const char* state = p.visibility == 2   ? "visible"
                          : p.visibility == 1 ? "estimated"
                          : im.absent[k]      ? "absent"
                                              : "unlabelled";
      out += prefix + std::string(keypointName(k)) + ",";
      out += p.labelled() ? number(p.pos.x) + "," + number(p.pos.y) : std::string(",");
      out += "," + std::to_string(p.visibility) + "," + state + "," + fw + "," +
             (im.flagged ? "1" : "0") + "\n";
    }
  }
  return out;
}

}  // namespace fj::core
