// Scoring detections against labels and aggregating them into the numbers of the report:
// per-point errors, per-joint and per-kind statistics, splits, verification quality, timing,
// fingertip boxes and sequence jitter. Qt-free; running the detector is in runner.h.
//
// Terms used throughout:
//  - labelled point: a joint with COCO visibility 1 or 2, or a gap with visibility 2 (annotators'
//    conventions for touching fingers differ too much to score gaps with visibility 1);
//  - evaluated image: the image was read and processed (not missing, no input error);
//  - accepted frame: the detector returned all joints, status Detected and no reasons: what the
//    robot would use. Accuracy figures are over accepted frames only; the detection rate of a
//    point is (located in an accepted frame) / (labelled in an evaluated image);
//  - bad frame: some labelled point lies beyond 0.5 FW from its detection.
#pragma once

#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "detector/detection_result.h"
#include "eval/metrics.h"
#include "io/coco.h"

namespace fj::core {

inline constexpr double kBadFrameFw = 0.5;  // a joint beyond this many FW makes a frame bad

struct ScoredPoint {
  int slot = 0;             // index into pointSlots()
  cv::Point2d truth{0, 0};  // image px
  int visibility = 0;
  bool detected = false;  // the result carries the point (it reached the joints stage)
  cv::Point2d detected_pos{0, 0};
  PointError error;  // valid when detected
};

// Everything known about one image of an evaluation.
struct ImageEval {
  std::string file;  // as listed, relative to the images folder
  bool in_labels = false;
  std::optional<std::string> subject_id, hand, table;
  std::map<std::string, bool> flags;  // boolean per-image fields of the labels, e.g. motion_blur
  std::map<std::string, std::string> fields;  // the values of the requested split fields
  bool moving =
      false;  // flagged as moving: motion_blur == true, fully_inside == false or moving == true
  std::string background;         // the empty-table frame used; empty when estimated
  std::string background_source;  // toString(BackgroundChoice::Source)

  bool missing = false;  // the image file does not exist
  std::string
      error;  // non-empty: not evaluated (unreadable, wrong size, background, detector error)
  DetectionResult result;
  bool has_joints = false;
  bool accepted = false;

  double fw_px = 0.0;     // the finger width that converts px to FW for this image (0 unknown)
  std::string fw_source;  // "labels", "detector" or ""
  std::vector<ScoredPoint> points;  // one per labelled point (also when not evaluated)
  double max_d_fw = std::numeric_limits<double>::quiet_NaN();  // over detected points
  bool bad = false;  // has_joints and some labelled joint (MCP, PIP or the thumb's IP, DIP; not
                     // a tip or a web) detected beyond kBadFrameFw

  std::vector<cv::Rect2d> boxes;  // person-drawn fingertip boxes, when known
  int tips_in_boxes = -1;         // frames with joints and boxes: tips placed in distinct boxes

  bool evaluated() const { return !missing && error.empty(); }
};

// True when the frame is the one a robot would use: all joints, status Detected and no reasons.
bool isAccepted(const DetectionResult& r);

// Fills `im.points`, `fw_px`, `max_d_fw`, `bad` and the box match from `im.result`, `labels`
// (may be null: nothing to score) and `im.boxes`. `im.has_joints` and `im.accepted` must be set.
// Directions: a joint is decomposed along its finger's detected vector, a gap along the hand's main
// axis (wrist towards fingers).
void scoreImage(ImageEval& im, const ImageLabels* labels);

struct PointSummary {
  std::string name;  // slot name, kind name or "all"
  int labelled = 0;  // labelled in evaluated images
  int detected = 0;  // of those, located in accepted frames
  double detection_rate = std::numeric_limits<double>::quiet_NaN();
  ErrorStats d, w, h;  // over the detected ones
};

struct SplitSummary {
  std::string key;    // "subject", "hand", "table", "flag:<name>" or "field:<name>"
  std::string value;  // e.g. "left"; "true"/"false" for flags
  int images = 0;     // evaluated images with labels
  int accepted = 0;
  PointSummary points;                 // all points of those images
  std::vector<PointSummary> per_kind;  // mcp, pip, dip, tip, gap: those labelled
};

struct VerificationSummary {
  bool enabled = true;
  int judged = 0;    // evaluated labelled images that reached the joints stage
  int rejected = 0;  // of those, not accepted
  int rejected_bad = 0, rejected_good = 0, accepted_bad = 0, accepted_good = 0;
  double precision = std::numeric_limits<double>::quiet_NaN();  // rejected_bad / rejected
  double recall = std::numeric_limits<double>::quiet_NaN();     // rejected_bad / all bad
  std::map<std::string, int>
      rejection_reasons;                       // frames with joints that were refused (all images)
  std::map<std::string, int> failure_reasons;  // frames that did not reach the joints (all images)
  int rejected_total = 0;                      // all evaluated images with joints that were refused
  int detected_with_reasons = 0;  // status Detected yet reasons given (a detector inconsistency)
};

struct StageStats {
  int frames = 0;
  MeanSd preprocessing, centre_rotation, tips_gaps, joints, verification, total;  // ms
};

struct TimingSummary {
  StageStats accepted;                         // accepted frames
  StageStats moving;                           // frames flagged as moving, whatever the outcome
  std::map<std::string, int> moving_outcomes;  // "accepted", "rejected", "no_hand", ...
  StageStats all;                              // every evaluated frame
};

struct BoxSummary {
  std::string source;  // the boxes file, or "labels" (fingertip_boxes of the labels)
  int images = 0;      // images with boxes
  int evaluated = 0;   // of those, read and processed
  int accepted = 0;
  int tips_detected = 0;            // 5 per accepted frame
  int tips_in_box = 0;              // tips placed in distinct boxes
  int frames_all_in_box = 0;        // accepted frames with all five tips in boxes
  int with_joints = 0;              // frames with joints, accepted or refused by verification
  int tips_in_box_with_joints = 0;  // their tips placed in distinct boxes (5 per frame possible)
  double share_of_detected =
      std::numeric_limits<double>::quiet_NaN();                    // tips_in_box / tips_detected
  double share_of_all = std::numeric_limits<double>::quiet_NaN();  // tips_in_box / (5 * evaluated)
};

struct JitterSummary {
  int frames = 0;  // images of the sequence (file-name order)
  int accepted_frames = 0;
  double fw_px = 0.0;  // median finger width over the frames (labels, else detector), 0 unknown
  struct Entry {
    int slot = 0;
    Jitter jitter;
  };
  std::vector<Entry> points;  // every slot detected in at least one frame
};

struct HandednessSummary {
  int labelled = 0;  // accepted frames whose labels give the hand side
  int correct = 0;
};

struct EvalSummary {
  int images_listed = 0;    // labels plus images only in the boxes file
  int labelled_images = 0;  // listed in the labels with at least one labelled point
  int evaluated = 0, missing = 0, errors = 0;
  int accepted = 0, rejected = 0, no_hand = 0;  // of the evaluated; rejected: status Rejected or
                                                // detected with reasons
  PointSummary overall;
  std::vector<PointSummary> per_point;  // slots with labelled points, in pointSlots() order
  std::vector<PointSummary> per_kind;   // kinds with labelled points, in pointKinds() order
  std::vector<SplitSummary> splits;
  HandednessSummary handedness;
  VerificationSummary verification;
  TimingSummary timing;
  std::optional<BoxSummary> boxes;
  std::optional<JitterSummary> jitter;
  std::vector<int>
      worst;  // indices into the images: accepted labelled frames by max_d_fw, worst first
};

struct SummaryOptions {
  bool verification_enabled = true;
  bool sequence = false;
  int worst_count = 10;
  std::string boxes_source;  // empty: no box statistics
};

// `images` in evaluation order; for a sequence, in file-name order.
EvalSummary summarise(const std::vector<ImageEval>& images, const SummaryOptions& options);

// Statistics of a set of scored points (those detected in accepted frames count as detected).
PointSummary summarisePoints(const std::string& name, const std::vector<const ImageEval*>& images,
                             int slot_filter = -1, std::string_view kind_filter = {});

// Where a result locates a slot; nullopt when it does not.
std::optional<cv::Point2d> detectedPosition(const DetectionResult& r, int slot);

}  // namespace fj::core
