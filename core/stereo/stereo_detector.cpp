#include "stereo/stereo_detector.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <future>

#include "detector/errors.h"
#include "detector/image_io.h"
#include "stereo/centre_line.h"

namespace fj::core {
namespace {

Eigen::Vector2d toEigen(cv::Point2f p) {
  return {p.x, p.y};
}

bool accepted(const DetectionResult& r) {
  return r.status == Status::Detected;
}

DetectionResult errorResult(const std::string& message, cv::Size size) {
  DetectionResult r;
  r.status = Status::Error;
  r.reasons = {Reason::ImageUnsupported};
  r.error_message = message;
  r.image_size = size;
  return r;
}

// Moves the detections of a joint onto the measured centre lines and onto a common image row
// (rectified, horizontal rig), the smallest change weighted by how uncertain each direction is.
void refineCorrespondence(StereoJoint& j, const CentreLineMeasurer& left_lines,
                          const CentreLineMeasurer& right_lines, double along_sigma_px,
                          double edge_sigma_px) {
  const auto ll = left_lines.measure(j.finger, j.kind, edge_sigma_px);
  const auto rl = right_lines.measure(j.finger, j.kind, edge_sigma_px);
  if (!ll || !rl) return;
  const Eigen::Vector2d ul = ll->direction, ur = rl->direction;
  const Eigen::Vector2d nl(-ul.y(), ul.x()), nr(-ur.y(), ur.x());
  // Onto the centre lines, keeping the detector's position along the finger.
  Eigen::Vector2d pl = ll->point + (j.left_px - ll->point).dot(ul) * ul;
  Eigen::Vector2d pr = rl->point + (j.right_px - rl->point).dot(ur) * ur;
  // The remaining disagreement in y, shared out in proportion to each coordinate's variance.
  const double e = pl.y() - pr.y();
  const double sa2 = along_sigma_px * along_sigma_px;
  const double scl = ll->sigma_px, scr = rl->sigma_px;
  const double den = sa2 * (ul.y() * ul.y() + ur.y() * ur.y()) + scl * scl * nl.y() * nl.y() +
                     scr * scr * nr.y() * nr.y();
  if (!(den > 1e-12)) return;
  const double lambda = e / den;
  pl += -lambda * (sa2 * ul.y() * ul + scl * scl * nl.y() * nl);
  pr += lambda * (sa2 * ur.y() * ur + scr * scr * nr.y() * nr);
  // A correction of more than half a finger width means the two detections are not of the same
  // place: keep them as they are and let the error checks judge.
  const double limit = 0.5 * std::min(ll->width_px, rl->width_px);
  if ((pl - j.left_px).norm() > limit || (pr - j.right_px).norm() > limit) return;
  j.refined = true;
  j.left_refined_px = pl;
  j.right_refined_px = pr;
}

}  // namespace

void StereoOptions::check() const {
  detector.check();
  auto bad = [](const char* field, const char* why) {
    throw Error(ErrorCode::InvalidOptions, field, why);
  };
  if (!(max_reprojection_px > 0.0 && max_reprojection_px < 1000.0))
    bad("stereo.max_reprojection_px", "must be in (0, 1000) px");
  if (!(max_epipolar_px > 0.0 && max_epipolar_px < 1000.0))
    bad("stereo.max_epipolar_px", "must be in (0, 1000) px");
  for (double v : along_sigma_px)
    if (!(v > 0.0 && v < 100.0)) bad("stereo.along_sigma_px", "must be in (0, 100) px");
  if (!(edge_sigma_px > 0.0 && edge_sigma_px < 100.0))
    bad("stereo.edge_sigma_px", "must be in (0, 100) px");
  if (!(min_parallax_deg >= 0.0 && min_parallax_deg < 90.0))
    bad("stereo.min_parallax_deg", "must be in [0, 90) deg");
  if (!(max_finger_height_spread_mm > 0.0))
    bad("stereo.max_finger_height_spread_mm", "must be positive");
  if (!(min_height_mm < max_height_mm) || !std::isfinite(min_height_mm) ||
      !std::isfinite(max_height_mm))
    bad("stereo.min_height_mm", "must be finite and below stereo.max_height_mm");
  targets.check();
}

struct StereoDetector::Detectors {
  Detector left, right;
};

StereoDetector::StereoDetector(const StereoCalibration& calibration, const StereoOptions& options)
    : calibration_(calibration), detectors_(std::make_unique<Detectors>()) {
  calibration_.check("calibration");
  rectification_ = StereoRectification::compute(calibration_);
  setOptions(options);
}

StereoDetector::~StereoDetector() = default;
StereoDetector::StereoDetector(StereoDetector&&) noexcept = default;
StereoDetector& StereoDetector::operator=(StereoDetector&&) noexcept = default;

void StereoDetector::setOptions(const StereoOptions& options) {
  options.check();
  const bool rectify_changed = options.rectify != options_.rectify;
  options_ = options;
  detectors_->left.setOptions(options.detector);
  detectors_->right.setOptions(options.detector);
  if (rectify_changed && (detectors_->left.hasBackground() || detectors_->right.hasBackground())) {
    // The stored backgrounds were prepared for the other mode: start again from the raw ones.
    setBackgrounds(raw_background_left_, raw_background_right_, background_noise_);
  }
}

void StereoDetector::setBackgrounds(const cv::Mat& left, const cv::Mat& right, double noise_sigma) {
  raw_background_left_ = left;
  raw_background_right_ = right;
  background_noise_ = noise_sigma;
  auto prepare = [&](const cv::Mat& raw, bool is_left) -> cv::Mat {
    if (raw.empty() || !options_.rectify) return raw;
    const cv::Mat bgr = toBgr8(raw, is_left ? "background_left" : "background_right");
    if (bgr.size() != rectification_.image_size) return bgr;  // the detector reports the mismatch
    return is_left ? rectification_.rectifyLeft(bgr) : rectification_.rectifyRight(bgr);
  };
  detectors_->left.setBackground(prepare(left, true), noise_sigma);
  detectors_->right.setBackground(prepare(right, false), noise_sigma);
}

const PinholeCamera& StereoDetector::leftCamera(bool rectified) const {
  return rectified ? rectification_.left : calibration_.left;
}
const PinholeCamera& StereoDetector::rightCamera(bool rectified) const {
  return rectified ? rectification_.right : calibration_.right;
}

StereoResult StereoDetector::detect(const cv::Mat& left_in, const cv::Mat& right_in) {
  const auto start = std::chrono::steady_clock::now();
  const cv::Size expected = calibration_.left.image_size;
  cv::Mat left, right;
  std::string problem;
  try {
    left = toBgr8(left_in, "left image");
    right = toBgr8(right_in, "right image");
  } catch (const Error& e) {
    problem = e.what();
  }
  if (problem.empty())
    for (const auto& [img, name] : {std::pair{&left, "left"}, std::pair{&right, "right"}})
      if (img->size() != expected) {
        problem = std::string("the ") + name + " image is " + std::to_string(img->cols) + "x" +
                  std::to_string(img->rows) + " px, the calibration's cameras " +
                  std::to_string(expected.width) + "x" + std::to_string(expected.height);
        break;
      }
  if (!problem.empty()) {
    StereoResult r;
    r.status = StereoStatus::Error;
    r.left = errorResult(problem, left_in.size());
    r.right = errorResult(problem, right_in.size());
    r.joints.resize(kStereoJointCount);
    for (int i = 0; i < kStereoJointCount; ++i) {
      r.joints[static_cast<std::size_t>(i)].finger =
          stereoJointIds()[static_cast<std::size_t>(i)].finger;
      r.joints[static_cast<std::size_t>(i)].kind =
          stereoJointIds()[static_cast<std::size_t>(i)].kind;
    }
    return r;
  }

  const bool rect = options_.rectify;
  if (rect) {
    left = rectification_.rectifyLeft(left);
    right = rectification_.rectifyRight(right);
  }
  DetectionResult lr, rr;
  if (options_.parallel) {
    auto future = std::async(std::launch::async, [&] { return detectors_->right.detect(right); });
    lr = detectors_->left.detect(left);
    rr = future.get();
  } else {
    lr = detectors_->left.detect(left);
    rr = detectors_->right.detect(right);
  }
  StereoResult r = triangulateDetections(std::move(lr), std::move(rr), rect, left, right);
  r.total_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return r;
}

StereoResult StereoDetector::triangulateDetections(DetectionResult left, DetectionResult right,
                                                   bool rectified, const cv::Mat& left_image,
                                                   const cv::Mat& right_image) const {
  StereoResult r;
  r.rectified = rectified;
  r.left = std::move(left);
  r.right = std::move(right);
  r.left_image = left_image;
  r.right_image = right_image;

  const bool la = accepted(r.left), ra = accepted(r.right);
  if (r.left.status == Status::Error || r.right.status == Status::Error)
    r.status = StereoStatus::Error;
  else if (la && ra)
    r.status = (r.left.hand != Handedness::Unknown && r.right.hand != Handedness::Unknown &&
                r.left.hand != r.right.hand)
                   ? StereoStatus::Mismatch
                   : StereoStatus::Triangulated;
  else if (la || ra)
    r.status = StereoStatus::SingleView;
  else if (r.left.status == Status::Rejected || r.right.status == Status::Rejected)
    r.status = StereoStatus::Rejected;
  else
    r.status = StereoStatus::NoHand;
  r.hand = la ? r.left.hand : (ra ? r.right.hand : Handedness::Unknown);
  if (r.hand == Handedness::Unknown && ra) r.hand = r.right.hand;

  const PinholeCamera& lc = leftCamera(rectified);
  const PinholeCamera& rc = rightCamera(rectified);
  const bool refine = options_.refine && rectified && !left_image.empty() && !right_image.empty() &&
                      r.status == StereoStatus::Triangulated && !rectification_.vertical;
  const cv::Mat none;
  const CentreLineMeasurer left_lines(refine ? left_image : none, r.left);
  const CentreLineMeasurer right_lines(refine ? right_image : none, r.right);
  const double scale = lc.image_size.width / 1024.0;
  r.joints.reserve(kStereoJointCount);
  for (const JointId& id : stereoJointIds()) {
    StereoJoint j;
    j.finger = id.finger;
    j.kind = id.kind;
    const Keypoint& kl = r.left.fingers[idx(id.finger)].joint(id.kind);
    const Keypoint& kr = r.right.fingers[idx(id.finger)].joint(id.kind);
    j.valid_left = kl.valid;
    j.valid_right = kr.valid;
    if (j.valid_left) j.left_px = toEigen(kl.pos);
    if (j.valid_right) j.right_px = toEigen(kr.pos);
    if (!j.valid_left) j.issues.push_back(JointIssue::NotInLeft);
    if (!j.valid_right) j.issues.push_back(JointIssue::NotInRight);
    j.left_refined_px = j.left_px;
    j.right_refined_px = j.right_px;
    if (r.status == StereoStatus::Triangulated && j.valid_left && j.valid_right) {
      if (refine)
        refineCorrespondence(j, left_lines, right_lines,
                             options_.along_sigma_px[static_cast<std::size_t>(id.kind)] * scale,
                             options_.edge_sigma_px * scale);
      finishJoint(j, lc, rc);
    }
    if (rectified) {
      if (j.valid_left) j.left_raw_px = rectification_.leftFromRectified(j.left_px);
      if (j.valid_right) j.right_raw_px = rectification_.rightFromRectified(j.right_px);
    } else {
      j.left_raw_px = j.left_px;
      j.right_raw_px = j.right_px;
    }
    r.joints.push_back(std::move(j));
  }
  // A finger lies on the table: its joints' heights differ by a few mm (knuckles higher than the
  // tip). A joint far off the median height of its finger's other joints has a wrong depth.
  for (Finger f : kAllFingers) {
    std::vector<double> heights;
    for (const StereoJoint& j : r.joints)
      if (j.finger == f && j.usable) heights.push_back(j.table_mm.z());
    if (heights.size() < 3) continue;
    std::nth_element(heights.begin(), heights.begin() + heights.size() / 2, heights.end());
    const double median = heights[heights.size() / 2];
    for (StereoJoint& j : r.joints)
      if (j.finger == f && j.usable &&
          std::abs(j.table_mm.z() - median) > options_.max_finger_height_spread_mm) {
        j.usable = false;
        j.issues.push_back(JointIssue::HeightImplausible);
      }
  }
  computeTargets(r);
  return r;
}

void StereoDetector::finishJoint(StereoJoint& j, const PinholeCamera& lc,
                                 const PinholeCamera& rc) const {
  TriangulationOptions topt;
  topt.min_parallax_deg = options_.min_parallax_deg;
  const Triangulation t = triangulate(lc, j.left_refined_px, rc, j.right_refined_px, topt);
  j.parallax_deg = t.parallax_deg;
  j.epipolar_px = epipolarDistancePx(lc, j.left_px, rc, j.right_px);
  if (t.failure == TriangulationFailure::BehindCamera) {
    j.issues.push_back(JointIssue::BehindCamera);
    return;
  }
  if (!t.ok()) {
    j.issues.push_back(JointIssue::Degenerate);
    return;
  }
  j.triangulated = true;
  j.table_mm = t.point;
  j.camera_mm = calibration_.left.toCamera(t.point);
  j.robot_mm = transformPoint(calibration_.table_to_robot, t.point);
  j.reprojection_left_px = (*lc.project(t.point) - j.left_px).norm();
  j.reprojection_right_px = (*rc.project(t.point) - j.right_px).norm();
  const double scale = lc.image_size.width / 1024.0;
  if (j.reprojection_left_px > options_.max_reprojection_px * scale)
    j.issues.push_back(JointIssue::ReprojectionLeft);
  if (j.reprojection_right_px > options_.max_reprojection_px * scale)
    j.issues.push_back(JointIssue::ReprojectionRight);
  if (j.epipolar_px > options_.max_epipolar_px * scale) j.issues.push_back(JointIssue::Epipolar);
  if (j.table_mm.z() < options_.min_height_mm || j.table_mm.z() > options_.max_height_mm)
    j.issues.push_back(JointIssue::HeightImplausible);
  j.usable = j.issues.empty();
}

void StereoDetector::computeTargets(StereoResult& r) const {
  std::array<double, kFingerCount> radii{};
  const PinholeCamera& lc = leftCamera(r.rectified);
  for (Finger f : kAllFingers) {
    // Depth of the finger: its usable PIP (else any usable joint) in the detection camera.
    double depth = 0.0;
    for (const StereoJoint& j : r.joints)
      if (j.finger == f && j.usable && (depth == 0.0 || j.kind == JointKind::Pip))
        depth = lc.toCamera(j.table_mm).z();
    radii[idx(f)] = fingerRadiusMm(r.left, f, depth, lc.fx, options_.targets);
  }
  r.targets = core::computeTargets(r.joints, radii, calibration_.table_to_robot);
}

void StereoDetector::applyStableJoints(StereoResult& result, const JointSet& stable) const {
  if (stable.points.size() != result.joints.size()) return;
  for (std::size_t k = 0; k < result.joints.size(); ++k) {
    StereoJoint& j = result.joints[k];
    const cv::Point3f& p = stable.points[k];
    if (!j.usable || !std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
    j.table_mm = Eigen::Vector3d(p.x, p.y, p.z);
    j.camera_mm = calibration_.left.toCamera(j.table_mm);
    j.robot_mm = transformPoint(calibration_.table_to_robot, j.table_mm);
  }
  computeTargets(result);
}

}  // namespace fj::core
