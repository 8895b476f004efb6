// The files of an evaluation report: report.json (everything, machine-readable), per_joint.csv,
// jitter.csv (sequences), report.md (a short summary linking the plots), and the overlays of the
// worst frames. Every file is written atomically. The plots themselves are drawn by ui/charts.
//
// per_joint.csv: one row per labelled joint (pointSlots() order), then one per kind ("all_mcp",
// "all_pip", "all_dip", "all_tip", "all_gap") and "all". Columns:
//   joint, kind, finger, labelled, detected, detection_rate,
//   d_median_px, d_p90_px, d_mean_px, d_max_px, d_median_fw, d_p90_fw, d_mean_fw,
//   within_30px, within_0_25fw, within_0_5fw,
//   w_mean_px, w_sd_px, w_median_abs_px, w_p90_abs_px, w_mean_fw, w_sd_fw,
//   h_mean_px, h_sd_px, h_median_abs_px, h_p90_abs_px, h_mean_fw, h_sd_fw,
//   then for e in d, w, h: e_bin_px_0-5px ... e_bin_px_gt30px, e_bin_fw_0-0.1fw ...
//   e_bin_fw_gt0.5fw
// Shares are fractions 0..1 of the detected points, bins are of |e| (upper edge inclusive); empty
// cells where nothing was detected.
// jitter.csv: joint, frames, steps, mean_x_px, mean_y_px, sd_px, sd_x_px, sd_y_px, max_step_px,
//   sd_fw, max_step_fw.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "eval/runner.h"

namespace fj::core {

inline constexpr int kReportVersion = 1;

// Files already written into the report folder, relative to it, for linking.
struct ReportFiles {
  std::vector<std::string> plots;
  std::vector<std::string> overlays;  // in summary.worst order
  std::vector<std::string> notes;     // e.g. why plots are missing
};

// Top-level keys: version, generator, inputs, definitions, counts, overall, per_kind, per_joint,
// splits, handedness, verification, timing_ms, boxes, jitter, worst, plots, notes, problems,
// images.
nlohmann::ordered_json reportJson(const EvalRun& run, const ReportFiles& files);
std::string perJointCsv(const EvalSummary& summary);
std::string jitterCsv(const EvalSummary& summary);
std::string reportMarkdown(const EvalRun& run, const ReportFiles& files);

// Creates `dir` if needed and checks that a file can be written there. Throws Error(WriteFailed)
// naming the folder. Call before a long run.
void prepareReportFolder(const std::filesystem::path& dir);

// Removes the plots and worst-case overlays an earlier `eval` run recorded in dir/report.json (and
// nothing else), so that a new run's folder never mixes two runs. Call it once the new evaluation
// has succeeded: a failed run leaves the earlier report whole.
void removeEarlierRunOutputs(const std::filesystem::path& dir);

// Writes report.json, per_joint.csv, report.md and, for sequences, jitter.csv. Throws
// Error(WriteFailed) naming the file.
void writeReport(const EvalRun& run, const ReportFiles& files, const std::filesystem::path& dir);

// The overlay of one evaluated frame: drawOverlay's layers, plus the labelled truth as white
// squares joined to the detection by a line, a red ring of radius 0.5 FW around truths detected
// beyond it, and a caption. Small frames are enlarged (to at least 800 px wide) for legibility.
cv::Mat drawEvaluationOverlay(const cv::Mat& frame, const ImageEval& image);

// Draws the overlay of each of summary.worst into dir/worst/NN_<stem>.png (re-reading the images).
// Returns the paths relative to `dir`; images that cannot be re-read are skipped with a note.
std::vector<std::string> writeWorstOverlays(const EvalRun& run, const std::filesystem::path& dir,
                                            std::vector<std::string>* notes = nullptr);

}  // namespace fj::core
