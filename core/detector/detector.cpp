#include "detector/detector.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "detector/errors.h"
#include "detector/image_io.h"
#include "detector/joints.h"
#include "detector/verification.h"

namespace fj::core {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

// Robust noise of a frame against a stored table: MAD of the differences in the border band,
// where the hand rarely is.
double noiseAgainst(const cv::Mat& small, const cv::Mat& table, double border_fraction) {
  const int w = small.cols, h = small.rows;
  const int band = std::max(2, static_cast<int>(border_fraction * std::min(w, h)));
  std::vector<int> diffs;
  diffs.reserve(4096);
  const int step = std::max(1, (2 * (w + h) * band) / 4000);
  for (int y = 0; y < h; y += 1) {
    const bool row_band = y < band || y >= h - band;
    const auto* a = small.ptr<cv::Vec3b>(y);
    const auto* b = table.ptr<cv::Vec3b>(y);
    for (int x = y % step; x < w; x += step) {
      if (!row_band && x >= band && x < w - band) continue;
      for (int c = 0; c < 3; ++c) diffs.push_back(std::abs(a[x][c] - b[x][c]));
    }
  }
  if (diffs.empty()) return 2.0;
  auto mid = diffs.begin() + static_cast<std::ptrdiff_t>(diffs.size() / 2);
  std::nth_element(diffs.begin(), mid, diffs.end());
  return std::max(1.0, 1.4826 * *mid);
}

Keypoint scaled(const Keypoint& k, int scale) {
  Keypoint out = k;
  if (k.valid) out.pos = toImagePx(k.pos, scale);
  return out;
}

}  // namespace

Detector::Detector(const DetectorOptions& options) {
  setOptions(options);
}

void Detector::setOptions(const DetectorOptions& options) {
  options.check();
  options_ = options;
  if (!lut_.matches(options_.segmentation)) lut_ = RateOfChangeLut(options_.segmentation);
  background_scale_ = 0;  // the processing width may have changed
}

void Detector::setBackground(const cv::Mat& background, double noise_sigma) {
  if (background.empty()) {
    background_.release();
    background_small_.release();
    background_scale_ = 0;
    return;
  }
  background_ = toBgr8(background, "background").clone();
  background_noise_ = noise_sigma;
  background_scale_ = 0;
}

DetectionResult Detector::detect(const cv::Mat& input, DetectionTrace* trace) {
  const auto t_start = Clock::now();
  DetectionResult res;
  auto fail = [&](Status status, Reason reason, const std::string& message) {
    res.status = status;
    res.reasons = {reason};
    res.error_message = message;
    res.timing.total_ms = msSince(t_start);
    return res;
  };

  // Stage 1: pre-processing and segmentation.
  cv::Mat frame;
  try {
    frame = toBgr8(input, "frame");
  } catch (const Error& e) {
    return fail(Status::Error, Reason::ImageUnsupported, e.what());
  }
  res.image_size = frame.size();
  if (hasBackground() && background_.size() != frame.size())
    return fail(Status::Error, Reason::BackgroundSizeMismatch,
                "background is " + std::to_string(background_.cols) + "x" +
                    std::to_string(background_.rows) + " px but the image is " +
                    std::to_string(frame.cols) + "x" + std::to_string(frame.rows) + " px");
  const int scale = processingScale(frame.cols, options_.segmentation);
  res.processing_scale = scale;
  DetectionTrace local;
  DetectionTrace& t = trace ? *trace : local;
  t.small = decimate(frame, scale);
  if (hasBackground()) {
    if (background_scale_ != scale) {
      background_small_ = decimate(background_, scale).clone();
      background_scale_ = scale;
    }
    t.table.image = background_small_;
    t.table.estimated = false;
    t.table.noise_sigma =
        background_noise_ > 0.0
            ? background_noise_
            : noiseAgainst(t.small, background_small_, options_.segmentation.border_fraction);
  } else {
    t.table = estimateTableFromBorder(t.small, options_.segmentation.border_fraction);
  }
  t.segmentation = segmentHand(t.small, t.table, lut_, options_.segmentation);
  res.timing.preprocessing_ms = msSince(t_start);
  const SegmentationResult& seg = t.segmentation;
  if (!seg.found) {
    res.status = Status::NoHand;
    res.reasons = {seg.reason.value_or(Reason::NoForeground)};
    res.timing.total_ms = msSince(t_start);
    return res;
  }
  res.hand_area_px = static_cast<float>(seg.area_px * scale * scale);
  auto finish = [&](Status status, std::vector<Reason> reasons) {
    res.status = status;
    res.reasons = std::move(reasons);
    res.timing.total_ms = msSince(t_start);
    return res;
  };

  // Stage 2: centre and rotation.
  const auto t2 = Clock::now();
  t.frame = estimateHandFrame(seg, options_.hand_frame);
  res.timing.centre_rotation_ms = msSince(t2);
  const HandFrame& hf = t.frame;
  {
    const int step = seg.contour.size() > 2000 ? 2 : 1;
    res.contour.reserve(seg.contour.size() / step + 1);
    for (std::size_t i = 0; i < seg.contour.size(); i += step) {
      const cv::Point2f p = toImagePx(cv::Point2f(seg.contour[i]), scale);
      res.contour.emplace_back(static_cast<int>(std::lround(p.x)),
                               static_cast<int>(std::lround(p.y)));
    }
  }
  if (!hf.valid) return finish(Status::Rejected, {hf.reason.value_or(Reason::WristNotFound)});
  res.centre = toImagePx(hf.centre, scale);
  res.axis_main = hf.axis_main;
  res.axis_minor = hf.axis_minor;
  res.sd_main_px = static_cast<float>(hf.sd_main * scale);
  res.sd_minor_px = static_cast<float>(hf.sd_minor * scale);
  res.palm_centre = toImagePx(hf.palm_centre, scale);
  res.palm_radius_px = static_cast<float>(hf.palm_radius * scale);
  res.wrist_cut = hf.wrist_cut;
  res.wrist_a = toImagePx(hf.wrist_a, scale);
  res.wrist_b = toImagePx(hf.wrist_b, scale);
  res.hand_touches_border = hf.hand_touches_border;

  // Stage 3: tips and gaps.
  const auto t3 = Clock::now();
  {
    cv::Mat g8;
    cv::cvtColor(t.small, g8, cv::COLOR_BGR2GRAY);
    g8.convertTo(t.grey, CV_32F);
    cv::GaussianBlur(t.grey, t.grey, cv::Size(0, 0), 0.8);
  }
  t.tips_gaps = findTipsAndGaps(t.grey, seg, hf, options_.tips_gaps, options_.hand_frame);
  res.timing.tips_gaps_ms = msSince(t3);
  const TipsGaps& tg = t.tips_gaps;
  for (const auto& c : tg.candidates) res.tip_candidates.push_back(toImagePx(c, scale));
  if (!tg.valid) return finish(Status::Rejected, {tg.reason.value_or(Reason::TooFewFingertips)});
  res.hand = tg.hand;
  for (int g = 0; g < kGapCount; ++g) {
    res.gaps[g] = {toImagePx(tg.gaps[g], scale), tg.gap_confidence[g], true};
    for (const auto& p : tg.split[g]) res.gap_splits[g].push_back(toImagePx(p, scale));
  }

  // Stage 4: joints.
  const auto t4 = Clock::now();
  const JointsResult joints = placeJoints(tg, hf, t.grey, options_.joints);
  res.timing.joints_ms = msSince(t4);
  res.finger_width_px = joints.finger_width * static_cast<float>(scale);
  for (int f = 0; f < kFingerCount; ++f) {
    const FingerResult& in = joints.fingers[f];
    FingerResult& out = res.fingers[f];
    out.tip = scaled(in.tip, scale);
    out.dip = scaled(in.dip, scale);
    out.pip = scaled(in.pip, scale);
    out.mcp = scaled(in.mcp, scale);
    out.base = toImagePx(in.base, scale);
    out.direction = in.direction;
    out.length_px = in.length_px * static_cast<float>(scale);
    out.width_px = in.width_px * static_cast<float>(scale);
    for (const auto& p : in.centre_line) out.centre_line.push_back(toImagePx(p, scale));
  }

  // Stage 5: verification.
  std::vector<Reason> reasons;
  if (options_.verification.enabled) {
    const auto t5 = Clock::now();
    reasons = verifyHand(joints, hf, seg, options_.verification);
    if (hf.hand_touches_border) reasons.insert(reasons.begin(), Reason::HandTouchesBorder);
    res.verified = true;
    res.timing.verification_ms = msSince(t5);
  }
  const Status status = reasons.empty() ? Status::Detected : Status::Rejected;
  return finish(status, std::move(reasons));
}

const Keypoint& FingerResult::joint(JointKind k) const {
  switch (k) {
    case JointKind::Tip:
      return tip;
    case JointKind::Dip:
      return dip;
    case JointKind::Pip:
      return pip;
    case JointKind::Mcp:
      return mcp;
  }
  return tip;
}

bool DetectionResult::hasJoints() const {
  return std::all_of(fingers.begin(), fingers.end(), [](const FingerResult& f) {
    return f.tip.valid && f.pip.valid && f.mcp.valid;
  });
}

bool DetectionResult::hasReason(Reason r) const {
  return std::find(reasons.begin(), reasons.end(), r) != reasons.end();
}

}  // namespace fj::core
