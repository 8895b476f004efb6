#include "eval/report.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "detector/atomic_file.h"
#include "detector/errors.h"
#include "detector/image_io.h"
#include "detector/overlay.h"
#include "io/json_text.h"

namespace fj::core {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

json num(double v, int digits = 4) {
  if (!std::isfinite(v)) return nullptr;
  const double f = std::pow(10.0, digits);
  return std::round(v * f) / f;
}

json pt(cv::Point2d p) {
  return json::array({num(p.x, 2), num(p.y, 2)});
}

std::string fmt(double v, int digits = 2) {
  if (!std::isfinite(v)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// Text from the labels inside a Markdown table cell: a '|' would end the cell, a line break the
// row.
std::string cell(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    if (c == '|')
      out += "\\|";
    else if (c == '\n' || c == '\r')
      out += ' ';
    else
      out += c;
  }
  return out;
}

// For Markdown: "-" instead of an empty cell.
std::string md(double v, int digits = 2) {
  const std::string s = fmt(v, digits);
  return s.empty() ? "-" : s;
}
std::string pct(double share, int digits = 1) {
  return std::isfinite(share) ? fmt(100.0 * share, digits) + " %" : "-";
}

json binsJson(const std::vector<double>& shares, const std::vector<double>& edges,
              const std::string& unit) {
  json j = json::object();
  const auto labels = binLabels(edges, unit);
  for (std::size_t i = 0; i < shares.size() && i < labels.size(); ++i)
    j[labels[i]] = num(shares[i]);
  return j;
}

json statsJson(const ErrorStats& s) {
  return json{{"n", s.n},
              {"mean_px", num(s.px.mean)},
              {"sd_px", num(s.px.sd)},
              {"median_abs_px", num(s.median_abs_px)},
              {"p90_abs_px", num(s.p90_abs_px)},
              {"max_abs_px", num(s.max_abs_px)},
              {"mean_fw", num(s.fw.mean)},
              {"sd_fw", num(s.fw.sd)},
              {"median_abs_fw", num(s.median_abs_fw)},
              {"p90_abs_fw", num(s.p90_abs_fw)},
              {"max_abs_fw", num(s.max_abs_fw)},
              {"within_30px", num(s.within_30px)},
              {"within_0_25fw", num(s.within_0_25fw)},
              {"within_0_5fw", num(s.within_0_5fw)},
              {"bins_px", binsJson(s.bins_px, pxBinEdges(), "px")},
              {"bins_fw", binsJson(s.bins_fw, fwBinEdges(), "fw")}};
}

json pointSummaryJson(const PointSummary& p) {
  return json{{"name", p.name},         {"labelled", p.labelled},
              {"detected", p.detected}, {"detection_rate", num(p.detection_rate)},
              {"d", statsJson(p.d)},    {"w", statsJson(p.w)},
              {"h", statsJson(p.h)}};
}

json stageJson(const StageStats& s) {
  auto ms = [](const MeanSd& m) { return json{{"mean", num(m.mean, 3)}, {"sd", num(m.sd, 3)}}; };
  return json{{"frames", s.frames},
              {"preprocessing", ms(s.preprocessing)},
              {"centre_rotation", ms(s.centre_rotation)},
              {"tips_gaps", ms(s.tips_gaps)},
              {"joints", ms(s.joints)},
              {"verification", ms(s.verification)},
              {"total", ms(s.total)}};
}

std::string outcome(const ImageEval& im) {
  if (im.missing) return "missing";
  if (!im.error.empty()) return "error";
  if (im.accepted) return "accepted";
  if (im.result.status == Status::NoHand) return "no_hand";
  return "rejected";
}

json imageJson(const ImageEval& im) {
  json j;
  j["file"] = im.file;
  j["in_labels"] = im.in_labels;
  j["subject_id"] = im.subject_id ? json(*im.subject_id) : json(nullptr);
  j["hand"] = im.hand ? json(*im.hand) : json(nullptr);
  j["table"] = im.table ? json(*im.table) : json(nullptr);
  json flags = json::object();
  for (const auto& [k, v] : im.flags) flags[k] = v;
  j["flags"] = flags;
  j["moving"] = im.moving;
  j["background"] = im.background.empty() ? json(nullptr) : json(im.background);
  j["background_source"] = im.background_source;
  j["outcome"] = outcome(im);
  if (!im.error.empty()) j["error"] = im.error;
  if (im.evaluated()) {
    j["status"] = std::string(toString(im.result.status));
    json reasons = json::array();
    for (Reason r : im.result.reasons) reasons.push_back(std::string(toString(r)));
    j["reasons"] = reasons;
    j["detected_hand"] = std::string(toString(im.result.hand));
    j["detector_finger_width_px"] = num(im.result.finger_width_px, 2);
    const StageTimes& t = im.result.timing;
    j["timing_ms"] = json{{"preprocessing", num(t.preprocessing_ms, 3)},
                          {"centre_rotation", num(t.centre_rotation_ms, 3)},
                          {"tips_gaps", num(t.tips_gaps_ms, 3)},
                          {"joints", num(t.joints_ms, 3)},
                          {"verification", num(t.verification_ms, 3)},
                          {"total", num(t.total_ms, 3)}};
  }
  j["fw_px"] = im.fw_px > 0 ? num(im.fw_px, 2) : json(nullptr);
  j["fw_source"] = im.fw_source.empty() ? json(nullptr) : json(im.fw_source);
  j["max_d_fw"] = num(im.max_d_fw);
  j["bad"] = im.bad;
  if (!im.boxes.empty()) {
    j["boxes"] = static_cast<int>(im.boxes.size());
    j["tips_in_boxes"] = im.tips_in_boxes >= 0 ? json(im.tips_in_boxes) : json(nullptr);
  }
  json points = json::array();
  for (const ScoredPoint& p : im.points) {
    json q;
    q["joint"] = std::string(pointSlots()[p.slot].name);
    q["truth"] = pt(p.truth);
    q["visibility"] = p.visibility;
    q["detected"] = p.detected ? pt(p.detected_pos) : json(nullptr);
    if (p.detected) {
      q["d_px"] = num(p.error.d_px, 3);
      q["w_px"] = num(p.error.w_px, 3);
      q["h_px"] = num(p.error.h_px, 3);
      q["d_fw"] = num(p.error.d_fw);
      q["w_fw"] = num(p.error.w_fw);
      q["h_fw"] = num(p.error.h_fw);
    }
    points.push_back(q);
  }
  j["points"] = points;
  return j;
}

json optPath(const std::optional<fs::path>& p) {
  return p ? json(p->string()) : json(nullptr);
}

std::string csvRow(const std::string& joint, const std::string& kind, const std::string& finger,
                   const PointSummary& p) {
  std::vector<std::string> c = {joint,
                                kind,
                                finger,
                                std::to_string(p.labelled),
                                std::to_string(p.detected),
                                fmt(p.detection_rate, 4)};
  auto add = [&](double v, int digits = 3) { c.push_back(fmt(v, digits)); };
  add(p.d.median_abs_px);
  add(p.d.p90_abs_px);
  add(p.d.px.mean);
  add(p.d.max_abs_px);
  add(p.d.median_abs_fw, 4);
  add(p.d.p90_abs_fw, 4);
  add(p.d.fw.mean, 4);
  add(p.d.within_30px, 4);
  add(p.d.within_0_25fw, 4);
  add(p.d.within_0_5fw, 4);
  for (const ErrorStats* e : {&p.w, &p.h}) {
    add(e->px.mean);
    add(e->px.sd);
    add(e->median_abs_px);
    add(e->p90_abs_px);
    add(e->fw.mean, 4);
    add(e->fw.sd, 4);
  }
  for (const ErrorStats* e : {&p.d, &p.w, &p.h}) {
    for (double v : e->bins_px) add(e->n > 0 ? v : NAN, 4);
    for (double v : e->bins_fw) add(e->n > 0 ? v : NAN, 4);
  }
  std::string line;
  for (std::size_t i = 0; i < c.size(); ++i) line += (i ? "," : "") + c[i];
  return line + "\n";
}

std::string slotFinger(const PointSlot& s) {
  return s.is_gap ? std::string() : std::string(toString(s.finger));
}

// Scales a result's geometry by an integer factor (pixel centres aligned), for enlarged overlays.
DetectionResult scaledResult(const DetectionResult& r, int s) {
  DetectionResult o = r;
  const float f = static_cast<float>(s);
  auto P = [&](cv::Point2f p) {
    return cv::Point2f((p.x + 0.5f) * f - 0.5f, (p.y + 0.5f) * f - 0.5f);
  };
  o.image_size = {r.image_size.width * s, r.image_size.height * s};
  for (auto& fr : o.fingers) {
    for (Keypoint* k : {&fr.tip, &fr.dip, &fr.pip, &fr.mcp}) k->pos = P(k->pos);
    fr.base = P(fr.base);
    fr.length_px *= f;
    fr.width_px *= f;
    for (auto& p : fr.centre_line) p = P(p);
  }
  for (auto& g : o.gaps) g.pos = P(g.pos);
  for (auto& split : o.gap_splits)
    for (auto& p : split) p = P(p);
  for (auto& p : o.contour) {
    const cv::Point2f q = P(cv::Point2f(static_cast<float>(p.x), static_cast<float>(p.y)));
    p = cv::Point(static_cast<int>(std::lround(q.x)), static_cast<int>(std::lround(q.y)));
  }
  for (auto& p : o.tip_candidates) p = P(p);
  o.finger_width_px *= f;
  o.centre = P(o.centre);
  o.sd_main_px *= f;
  o.sd_minor_px *= f;
  o.palm_centre = P(o.palm_centre);
  o.palm_radius_px *= f;
  o.wrist_a = P(o.wrist_a);
  o.wrist_b = P(o.wrist_b);
  return o;
}

// Median finger width (px) of the evaluated labelled images; NaN when none is known.
double medianFingerWidth(const EvalRun& run) {
  std::vector<double> fw;
  for (const ImageEval& im : run.images)
    if (im.in_labels && im.evaluated() && im.fw_px > 0) fw.push_back(im.fw_px);
  return percentile(fw, 0.5);
}

}  // namespace

json reportJson(const EvalRun& run, const ReportFiles& files) {
  const EvalSummary& s = run.summary;
  json j;
  j["version"] = kReportVersion;
  j["generator"] = "fingerjoint-cli eval";
  j["inputs"] = json{{"labels", run.config.labels.string()},
                     {"images_dir", run.images_dir.string()},
                     {"background", optPath(run.config.background)},
                     {"boxes", optPath(run.config.boxes)},
                     {"subjects", optPath(run.config.subjects)},
                     {"backgrounds_dir", optPath(run.config.backgrounds_dir)},
                     {"options", optPath(run.config.options_file)},
                     {"verification", run.options.verification.enabled},
                     {"sequence", run.sequence}};
  j["definitions"] = json{
      {"px",
       "image px of the evaluated frame, origin at the centre of the top-left pixel, x right, y "
       "down"},
      {"fw",
       "finger widths: px divided by the image's labelled finger_width_px, else by the detector's "
       "estimate"},
      {"d", "Euclidean distance between detection and truth"},
      {"w",
       "error along the detected finger vector (base to tip; the hand's main axis for gaps); "
       "positive: detection towards the fingertip"},
      {"h",
       "error across the finger vector; positive: to the side of the vector turned +90 deg in "
       "image coordinates"},
      {"labelled", "joints with visibility 1 or 2, gaps with visibility 2, in evaluated images"},
      {"accepted", "all joints found, status detected, no reasons: the frame a robot would use"},
      {"detection_rate", "located in an accepted frame / labelled"},
      {"shares",
       "fractions 0..1 of the detected points; bins of |e|, upper edge inclusive; gt = beyond "
       "(failure bin)"},
      {"bad_frame",
       "some labelled joint (MCP, PIP or the thumb's IP, DIP; not a tip or a web) detected "
       "beyond 0.5 FW"}};
  j["counts"] = json{{"images_listed", s.images_listed},
                     {"labelled_images", s.labelled_images},
                     {"evaluated", s.evaluated},
                     {"missing", s.missing},
                     {"errors", s.errors},
                     {"accepted", s.accepted},
                     {"rejected", s.rejected},
                     {"no_hand", s.no_hand},
                     {"median_fw_px", num(medianFingerWidth(run), 2)}};
  j["overall"] = pointSummaryJson(s.overall);
  j["per_kind"] = json::array();
  for (const auto& p : s.per_kind) j["per_kind"].push_back(pointSummaryJson(p));
  j["per_joint"] = json::array();
  for (const auto& p : s.per_point) j["per_joint"].push_back(pointSummaryJson(p));
  json splits = json::object();
  for (const auto& g : s.splits) {
    if (!splits.contains(g.key)) splits[g.key] = json::array();
    splits[g.key].push_back(json{{"value", g.value},
                                 {"images", g.images},
                                 {"accepted", g.accepted},
                                 {"labelled", g.points.labelled},
                                 {"detected", g.points.detected},
                                 {"detection_rate", num(g.points.detection_rate)},
                                 {"d", statsJson(g.points.d)}});
    json kinds = json::object();
    for (const auto& k : g.per_kind)
      kinds[k.name] = json{{"labelled", k.labelled},
                           {"detected", k.detected},
                           {"detection_rate", num(k.detection_rate)},
                           {"d", statsJson(k.d)},
                           {"w", statsJson(k.w)}};
    splits[g.key].back()["per_kind"] = kinds;
  }
  j["splits"] = splits;
  j["handedness"] = json{
      {"labelled", s.handedness.labelled},
      {"correct", s.handedness.correct},
      {"share_correct", s.handedness.labelled
                            ? num(static_cast<double>(s.handedness.correct) / s.handedness.labelled)
                            : json(nullptr)}};
  const VerificationSummary& v = s.verification;
  j["verification"] = json{{"enabled", v.enabled},
                           {"judged", v.judged},
                           {"rejected", v.rejected},
                           {"rejected_bad", v.rejected_bad},
                           {"rejected_good", v.rejected_good},
                           {"accepted_bad", v.accepted_bad},
                           {"accepted_good", v.accepted_good},
                           {"precision", num(v.precision)},
                           {"recall", num(v.recall)},
                           {"rejected_all_images", v.rejected_total},
                           {"rejection_reasons", v.rejection_reasons},
                           {"failures_before_joints", v.failure_reasons},
                           {"detected_with_reasons", v.detected_with_reasons}};
  json moving_outcomes = json::object();
  for (const auto& [k, n] : s.timing.moving_outcomes) moving_outcomes[k] = n;
  j["timing_ms"] = json{{"accepted", stageJson(s.timing.accepted)},
                        {"moving", stageJson(s.timing.moving)},
                        {"moving_outcomes", moving_outcomes},
                        {"all", stageJson(s.timing.all)}};
  if (s.boxes) {
    const BoxSummary& b = *s.boxes;
    j["boxes"] = json{{"source", b.source},
                      {"images", b.images},
                      {"evaluated", b.evaluated},
                      {"accepted", b.accepted},
                      {"tips_detected", b.tips_detected},
                      {"tips_in_box", b.tips_in_box},
                      {"frames_all_in_box", b.frames_all_in_box},
                      {"with_joints", b.with_joints},
                      {"tips_in_box_with_joints", b.tips_in_box_with_joints},
                      {"share_of_detected", num(b.share_of_detected)},
                      {"share_of_all", num(b.share_of_all)}};
  } else {
    j["boxes"] = nullptr;
  }
  if (s.jitter) {
    const JitterSummary& js = *s.jitter;
    json pts = json::array();
    for (const auto& e : js.points) {
      const double fw = js.fw_px > 0 ? js.fw_px : NAN;
      pts.push_back(json{{"joint", std::string(pointSlots()[e.slot].name)},
                         {"frames", e.jitter.frames},
                         {"steps", e.jitter.steps},
                         {"mean_px", pt(e.jitter.mean)},
                         {"sd_px", num(e.jitter.sd_px)},
                         {"sd_x_px", num(e.jitter.sd_x_px)},
                         {"sd_y_px", num(e.jitter.sd_y_px)},
                         {"max_step_px", num(e.jitter.max_step_px)},
                         {"sd_fw", num(e.jitter.sd_px / fw)},
                         {"max_step_fw", num(e.jitter.max_step_px / fw)}});
    }
    j["jitter"] = json{{"frames", js.frames},
                       {"accepted_frames", js.accepted_frames},
                       {"fw_px", num(js.fw_px, 2)},
                       {"points", pts}};
  } else {
    j["jitter"] = nullptr;
  }
  j["worst"] = json::array();
  for (std::size_t i = 0; i < s.worst.size(); ++i) {
    const ImageEval& im = run.images[s.worst[i]];
    j["worst"].push_back(json{{"file", im.file},
                              {"max_d_fw", num(im.max_d_fw)},
                              {"overlay", i < files.overlays.size() && !files.overlays[i].empty()
                                              ? json(files.overlays[i])
                                              : json(nullptr)}});
  }
  j["plots"] = files.plots;
  j["notes"] = files.notes;
  j["problems"] = json::array();
  for (const ImageEval& im : run.images)
    if (!im.evaluated())
      j["problems"].push_back(
          json{{"file", im.file}, {"kind", im.missing ? "missing" : "error"}, {"error", im.error}});
  j["images"] = json::array();
  for (const ImageEval& im : run.images) j["images"].push_back(imageJson(im));
  return j;
}

std::string perJointCsv(const EvalSummary& s) {
  std::string out =
      "joint,kind,finger,labelled,detected,detection_rate,"
      "d_median_px,d_p90_px,d_mean_px,d_max_px,d_median_fw,d_p90_fw,d_mean_fw,"
      "within_30px,within_0_25fw,within_0_5fw,"
      "w_mean_px,w_sd_px,w_median_abs_px,w_p90_abs_px,w_mean_fw,w_sd_fw,"
      "h_mean_px,h_sd_px,h_median_abs_px,h_p90_abs_px,h_mean_fw,h_sd_fw";
  for (const char* e : {"d", "w", "h"}) {
    for (const auto& l : binLabels(pxBinEdges(), "px"))
      out += std::string(",") + e + "_bin_px_" + l;
    for (const auto& l : binLabels(fwBinEdges(), "fw"))
      out += std::string(",") + e + "_bin_fw_" + l;
  }
  out += "\n";
  for (const PointSummary& p : s.per_point) {
    const PointSlot& slot = pointSlots()[*pointSlotIndex(p.name)];
    out += csvRow(p.name, std::string(slot.kind_name), slotFinger(slot), p);
  }
  for (const PointSummary& p : s.per_kind) out += csvRow("all_" + p.name, p.name, "", p);
  out += csvRow("all", "all", "", s.overall);
  return out;
}

std::string jitterCsv(const EvalSummary& s) {
  std::string out =
      "joint,frames,steps,mean_x_px,mean_y_px,sd_px,sd_x_px,sd_y_px,max_step_px,sd_fw,max_step_"
      "fw\n";
  if (!s.jitter) return out;
  const double fw = s.jitter->fw_px > 0 ? s.jitter->fw_px : NAN;
  for (const auto& e : s.jitter->points) {
    const Jitter& j = e.jitter;
    out += std::string(pointSlots()[e.slot].name) + "," + std::to_string(j.frames) + "," +
           std::to_string(j.steps) + "," + fmt(j.mean.x) + "," + fmt(j.mean.y) + "," +
           fmt(j.sd_px, 3) + "," + fmt(j.sd_x_px, 3) + "," + fmt(j.sd_y_px, 3) + "," +
           fmt(j.max_step_px, 3) + "," + fmt(j.sd_px / fw, 4) + "," + fmt(j.max_step_px / fw, 4) +
           "\n";
  }
  return out;
}

std::string reportMarkdown(const EvalRun& run, const ReportFiles& files) {
  const EvalSummary& s = run.summary;
  std::ostringstream o;
  o << "# Evaluation report\n\n";
  o << "- Labels: `" << run.config.labels.string() << "`, images: `" << run.images_dir.string()
    << "`\n";
  o << "- Verification " << (run.options.verification.enabled ? "on" : "off")
    << (run.sequence ? "; sequence of one still hand (jitter below)" : "") << "\n";
  if (run.config.boxes) o << "- Fingertip boxes: `" << run.config.boxes->string() << "`\n";
  o << "- Units: px of the image; FW = finger widths (labelled finger_width_px, else the "
       "detector's "
       "estimate). Accuracy is over accepted frames (all joints, status detected, no reasons).\n\n";

  o << "## Key numbers\n\n| | |\n|---|---|\n";
  o << "| Images listed / evaluated | " << s.images_listed << " / " << s.evaluated << " |\n";
  if (s.missing || s.errors)
    o << "| Missing / errors | " << s.missing << " / " << s.errors << " |\n";
  o << "| Accepted / rejected / no hand | " << s.accepted << " / " << s.rejected << " / "
    << s.no_hand << " |\n";
  o << "| Labelled images | " << s.labelled_images << " |\n";
  o << "| Labelled points, detected | " << s.overall.labelled << ", " << s.overall.detected << " ("
    << pct(s.overall.detection_rate) << ") |\n";
  o << "| Within 0.25 FW / 0.5 FW | " << pct(s.overall.d.within_0_25fw) << " / "
    << pct(s.overall.d.within_0_5fw) << " |\n";
  const double fw = medianFingerWidth(run);
  o << "| Within 30 px (paper: 94.2 % at FW 58.4 px) | " << pct(s.overall.d.within_30px);
  if (std::isfinite(fw))
    o << " (median FW here " << md(fw, 1) << " px: 30 px = " << md(30.0 / fw, 2) << " FW)";
  o << " |\n";
  o << "| d median / p90 | " << md(s.overall.d.median_abs_px) << " / " << md(s.overall.d.p90_abs_px)
    << " px, " << md(s.overall.d.median_abs_fw, 3) << " / " << md(s.overall.d.p90_abs_fw, 3)
    << " FW |\n";
  if (s.handedness.labelled)
    o << "| Hand side correct | " << s.handedness.correct << " of " << s.handedness.labelled
      << " |\n";
  if (s.boxes)
    o << "| Detected tips in a person-drawn box | " << pct(s.boxes->share_of_detected) << " ("
      << s.boxes->tips_in_box << " of " << s.boxes->tips_detected << "; " << s.boxes->accepted
      << " of " << s.boxes->evaluated << " box images accepted) |\n";
  if (s.boxes && s.boxes->with_joints > s.boxes->accepted)
    o << "| ... including frames refused by verification | "
      << pct(static_cast<double>(s.boxes->tips_in_box_with_joints) /
             (kFingerCount * s.boxes->with_joints))
      << " (" << s.boxes->with_joints << " frames with joints) |\n";
  o << "\n";

  auto pointTable = [&](const std::vector<PointSummary>& rows) {
    o << "| Point | Labelled | Detected | d median (FW) | d p90 (FW) | <= 0.25 FW | <= 0.5 FW | <= "
         "30 px "
         "| w mean ± sd (px) | h mean ± sd (px) |\n|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& p : rows)
      o << "| " << p.name << " | " << p.labelled << " | " << p.detected << " ("
        << pct(p.detection_rate, 0) << ") | " << md(p.d.median_abs_fw, 3) << " | "
        << md(p.d.p90_abs_fw, 3) << " | " << pct(p.d.within_0_25fw) << " | "
        << pct(p.d.within_0_5fw) << " | " << pct(p.d.within_30px) << " | " << md(p.w.px.mean, 1)
        << " ± " << md(p.w.px.sd, 1) << " | " << md(p.h.px.mean, 1) << " ± " << md(p.h.px.sd, 1)
        << " |\n";
    o << "\n";
  };
  auto binsRow = [&](const char* name, const std::vector<double>& shares) {
    o << "| " << name;
    for (double v : shares) o << " | " << (s.overall.d.n > 0 ? pct(v) : std::string("-"));
    o << " |\n";
  };
  o << "Distance d of all detected points, share per bin (the last one is the paper's failure "
       "bin):\n\n| ";
  auto label = [](std::string l) { return l.rfind("gt", 0) == 0 ? "> " + l.substr(2) : l; };
  for (const auto& l : binLabels(pxBinEdges(), " px")) o << " | " << label(l);
  o << " |\n|---|---|---|---|---|---|---|---|\n";
  binsRow("d", s.overall.d.bins_px);
  o << "\n| ";
  for (const auto& l : binLabels(fwBinEdges(), " FW")) o << " | " << label(l);
  o << " |\n|---|---|---|---|---|---|---|\n";
  binsRow("d", s.overall.d.bins_fw);
  o << "\n## Per joint\n\n";
  pointTable(s.per_point);
  o << "## Per kind\n\n";
  std::vector<PointSummary> kinds = s.per_kind;
  kinds.push_back(s.overall);
  pointTable(kinds);

  if (!s.splits.empty()) {
    // Per kind: the share within 0.5 FW and the mean signed error along the finger (a bias, e.g.
    // of one annotator's convention against another's).
    std::vector<std::string> split_kinds;
    for (std::string_view k : pointKinds())
      for (const auto& g : s.splits)
        if (std::any_of(g.per_kind.begin(), g.per_kind.end(),
                        [&](const PointSummary& p) { return p.name == k; })) {
          split_kinds.emplace_back(k);
          break;
        }
    o << "## Splits\n\nPer kind: the share within 0.5 FW, and the mean signed error along the "
         "finger (w, FW; for gaps along the hand's main axis).\n\n"
         "| Split | Images | Accepted | Detected points | <= 0.5 FW | d median (FW) |";
    for (const auto& k : split_kinds) o << " " << k << " <= 0.5 FW | " << k << " w mean |";
    o << "\n|---|---|---|---|---|---|";
    for (std::size_t i = 0; i < split_kinds.size(); ++i) o << "---|---|";
    o << "\n";
    for (const auto& g : s.splits) {
      o << "| " << cell(g.key + " = " + g.value) << " | " << g.images << " | " << g.accepted
        << " | " << g.points.detected << " of " << g.points.labelled << " | "
        << pct(g.points.d.within_0_5fw) << " | " << md(g.points.d.median_abs_fw, 3) << " |";
      for (const auto& k : split_kinds) {
        const auto it = std::find_if(g.per_kind.begin(), g.per_kind.end(),
                                     [&](const PointSummary& p) { return p.name == k; });
        if (it == g.per_kind.end() || it->detected == 0)
          o << " - | - |";
        else
          o << " " << pct(it->d.within_0_5fw) << " | " << md(it->w.fw.mean, 2) << " |";
      }
      o << "\n";
    }
    o << "\n";
  }

  const VerificationSummary& v = s.verification;
  o << "## Verification\n\n";
  if (!v.enabled) {
    o << "Switched off (--no-verify).\n\n";
  } else {
    o << "Of " << v.judged << " labelled frames that reached the joints, " << v.rejected
      << " were rejected; " << v.rejected_bad
      << " of those really had a joint (MCP, PIP, DIP) beyond 0.5 FW (precision "
      << pct(v.precision) << "). Of " << v.rejected_bad + v.accepted_bad << " bad frames, "
      << v.rejected_bad << " were rejected (recall " << pct(v.recall) << ").\n\n";
  }
  if (!v.rejection_reasons.empty()) {
    o << "Rejection reasons (all images with joints): ";
    bool first = true;
    for (const auto& [k, n] : v.rejection_reasons)
      o << (first ? "" : ", ") << k << " " << n, first = false;
    o << ".\n\n";
  }
  if (!v.failure_reasons.empty()) {
    o << "Failures before the joints: ";
    bool first = true;
    for (const auto& [k, n] : v.failure_reasons)
      o << (first ? "" : ", ") << k << " " << n, first = false;
    o << ".\n\n";
  }
  if (v.detected_with_reasons > 0)
    o << "**Note:** " << v.detected_with_reasons
      << " frames came back with status `detected` *and* reasons; they are counted as rejected "
         "here.\n\n";

  o << "## Timing (ms per frame, mean ± sd, one thread, as measured by the detector)\n\n| Stage | "
       "Accepted frames (n = "
    << s.timing.accepted.frames << ") | Flagged moving (n = " << s.timing.moving.frames
    << ") | All (n = " << s.timing.all.frames << ") |\n|---|---|---|---|\n";
  auto row = [&](const char* name, auto member) {
    o << "| " << name;
    for (const StageStats* st : {&s.timing.accepted, &s.timing.moving, &s.timing.all}) {
      const MeanSd& m = st->*member;
      o << " | " << (st->frames ? md(m.mean, 2) + " ± " + md(m.sd, 2) : std::string("-"));
    }
    o << " |\n";
  };
  row("Pre-processing", &StageStats::preprocessing);
  row("Centre and rotation", &StageStats::centre_rotation);
  row("Tips and gaps", &StageStats::tips_gaps);
  row("Joints", &StageStats::joints);
  row("Verification", &StageStats::verification);
  row("Total", &StageStats::total);
  o << "\n";

  if (s.jitter) {
    o << "## Jitter over the sequence (" << s.jitter->frames << " frames, "
      << s.jitter->accepted_frames
      << " accepted)\n\n| Point | Frames | SD (px) | Max frame-to-frame step (px) "
         "|\n|---|---|---|---|\n";
    for (const auto& e : s.jitter->points)
      o << "| " << pointSlots()[e.slot].name << " | " << e.jitter.frames << " | "
        << md(e.jitter.sd_px) << " | " << md(e.jitter.max_step_px) << " |\n";
    o << "\nAlso in `jitter.csv`.\n\n";
  }

  if (!files.plots.empty()) {
    o << "## Plots\n\n";
    for (const auto& p : files.plots) o << "![" << p << "](" << p << ")\n\n";
  }
  if (!s.worst.empty()) {
    o << "## Worst accepted frames (largest error, FW)\n\n";
    for (std::size_t i = 0; i < s.worst.size(); ++i) {
      const ImageEval& im = run.images[s.worst[i]];
      o << i + 1 << ". " << im.file << ": " << md(im.max_d_fw, 3) << " FW";
      if (i < files.overlays.size() && !files.overlays[i].empty())
        o << " ([overlay](" << files.overlays[i] << "))";
      o << "\n";
    }
    o << "\n";
  }
  std::vector<const ImageEval*> problems;
  for (const ImageEval& im : run.images)
    if (!im.evaluated()) problems.push_back(&im);
  if (!problems.empty()) {
    o << "## Problems (" << problems.size() << " images not evaluated)\n\n";
    for (std::size_t i = 0; i < problems.size() && i < 20; ++i)
      o << "- " << problems[i]->error << "\n";
    if (problems.size() > 20) o << "- ... (all in report.json, `problems`)\n";
    o << "\n";
  }
  for (const auto& n : files.notes) o << "- Note: " << n << "\n";
  o << "\nFull data: `report.json`, `per_joint.csv`" << (s.jitter ? ", `jitter.csv`" : "") << ".\n";
  return o.str();
}

void prepareReportFolder(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir, ec))
    throw Error(ErrorCode::WriteFailed, dir.string(),
                "cannot create the report folder" + (ec ? ": " + ec.message() : std::string()));
  const fs::path probe = dir / ".fingerjoint-write-test";
  writeFileAtomically(probe, "");
  fs::remove(probe, ec);
}

void removeEarlierRunOutputs(const fs::path& dir) {
  // Only what an earlier `fingerjoint-cli eval` recorded in its report.json, and of that only its
  // plots (PNG files in the folder itself) and worst-case overlays (worst/NN_*.png), regular files
  // in real folders (not reached through a symbolic link). Nothing else is touched.
  std::error_code ec;
  const fs::path old_report = dir / "report.json";
  if (!fs::is_regular_file(fs::symlink_status(old_report, ec))) return;
  json old;
  try {
    old = json::parse(readFile(old_report));
  } catch (const std::exception&) {
    return;
  }
  if (!old.is_object() || !old.contains("generator") || old["generator"] != "fingerjoint-cli eval")
    return;
  auto isPng = [](const std::string& name) {
    return name.size() > 4 && name.compare(name.size() - 4, 4, ".png") == 0 &&
           name.find('/') == std::string::npos && name.find('\\') == std::string::npos &&
           name[0] != '.';
  };
  std::vector<fs::path> remove;
  if (old.contains("plots") && old["plots"].is_array())
    for (const json& p : old["plots"])
      if (p.is_string() && isPng(p.get<std::string>()))
        remove.push_back(dir / p.get<std::string>());
  const bool worst_dir = fs::is_directory(fs::symlink_status(dir / "worst", ec));
  if (worst_dir && old.contains("worst") && old["worst"].is_array())
    for (const json& w : old["worst"]) {
      if (!w.is_object() || !w.contains("overlay") || !w["overlay"].is_string()) continue;
      const std::string rel = w["overlay"].get<std::string>();
      if (rel.rfind("worst/", 0) != 0) continue;
      const std::string name = rel.substr(6);
      if (isPng(name) && name.size() > 3 && std::isdigit(static_cast<unsigned char>(name[0])) &&
          std::isdigit(static_cast<unsigned char>(name[1])) && name[2] == '_')
        remove.push_back(dir / "worst" / name);
    }
  for (const fs::path& p : remove)
    if (fs::is_regular_file(fs::symlink_status(p, ec))) fs::remove(p, ec);
}

void writeReport(const EvalRun& run, const ReportFiles& files, const fs::path& dir) {
  writeFileAtomically(dir / "report.json", jsonText(reportJson(run, files), 2) + "\n");
  writeFileAtomically(dir / "per_joint.csv", perJointCsv(run.summary));
  if (run.summary.jitter) writeFileAtomically(dir / "jitter.csv", jitterCsv(run.summary));
  writeFileAtomically(dir / "report.md", reportMarkdown(run, files));
}

cv::Mat drawEvaluationOverlay(const cv::Mat& frame, const ImageEval& im) {
  const cv::Mat bgr = toBgr8(frame, "overlay frame");
  const int s = std::max(1, (800 + bgr.cols - 1) / bgr.cols);
  cv::Mat big = bgr;
  if (s > 1) cv::resize(bgr, big, cv::Size(), s, s, cv::INTER_CUBIC);
  cv::Mat out = drawOverlay(big, scaledResult(im.result, s));
  const double unit = std::max(1.0, std::min(out.cols, out.rows) / 300.0);
  const int thin = std::max(1, static_cast<int>(std::lround(unit)));
  const int half = std::max(3, static_cast<int>(std::lround(3.0 * unit)));
  auto P = [&](cv::Point2d p) {
    return cv::Point(static_cast<int>(std::lround(((p.x + 0.5) * s - 0.5) * 16)),
                     static_cast<int>(std::lround(((p.y + 0.5) * s - 0.5) * 16)));
  };
  const double fw = im.fw_px > 0 ? im.fw_px : 0.0;
  for (const ScoredPoint& p : im.points) {
    const cv::Point t = P(p.truth);
    if (p.detected) {
      cv::line(out, t, P(p.detected_pos), cv::Scalar(0, 0, 0), thin + 2, cv::LINE_AA, 4);
      cv::line(out, t, P(p.detected_pos), cv::Scalar(255, 255, 255), thin, cv::LINE_AA, 4);
      if (fw > 0 && p.error.d_fw > kBadFrameFw)
        cv::circle(out, t, static_cast<int>(std::lround(kBadFrameFw * fw * s * 16)),
                   cv::Scalar(40, 40, 230), thin, cv::LINE_AA, 4);
    }
    const cv::Point h(half * 16, half * 16);
    cv::rectangle(out, t - h, t + h, cv::Scalar(0, 0, 0), thin + 2, cv::LINE_AA, 4);
    cv::rectangle(out, t - h, t + h, cv::Scalar(255, 255, 255), thin, cv::LINE_AA, 4);
  }
  auto text = [&](const std::string& str, int y, double font) {
    const cv::Point at(static_cast<int>(6 * unit), y);
    cv::putText(out, str, at, cv::FONT_HERSHEY_SIMPLEX, font, cv::Scalar(0, 0, 0), thin + 2,
                cv::LINE_AA);
    cv::putText(out, str, at, cv::FONT_HERSHEY_SIMPLEX, font, cv::Scalar(255, 255, 255), thin,
                cv::LINE_AA);
  };
  std::string caption = im.file;
  if (std::isfinite(im.max_d_fw)) caption += "   max error " + fmt(im.max_d_fw, 2) + " FW";
  if (fw > 0) caption += " (FW " + fmt(fw, 1) + " px)";
  text(caption, out.rows - static_cast<int>(20 * unit), 0.4 * unit);
  text("truth: white squares, line to the detection; red ring (radius 0.5 FW): failure",
       out.rows - static_cast<int>(7 * unit), 0.3 * unit);
  return out;
}

std::vector<std::string> writeWorstOverlays(const EvalRun& run, const fs::path& dir,
                                            std::vector<std::string>* notes) {
  std::vector<std::string> out;
  if (run.summary.worst.empty()) return out;
  std::error_code ec;
  fs::create_directories(dir / "worst", ec);
  if (ec)
    throw Error(ErrorCode::WriteFailed, (dir / "worst").string(),
                "cannot create folder: " + ec.message());
  for (std::size_t i = 0; i < run.summary.worst.size(); ++i) {
    const ImageEval& im = run.images[run.summary.worst[i]];
    std::string number = std::to_string(i + 1);
    if (number.size() < 2) number.insert(number.begin(), '0');
    const std::string rel = "worst/" + number + "_" + fs::path(im.file).stem().string() + ".png";
    try {
      saveImage(dir / rel, drawEvaluationOverlay(loadImage(run.images_dir / im.file), im));
      out.push_back(rel);
    } catch (const Error& e) {
      if (notes) notes->push_back(std::string("overlay not written: ") + e.what());
      out.push_back("");
    }
  }
  return out;
}

}  // namespace fj::core
