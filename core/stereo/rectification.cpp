#include "stereo/rectification.h"

#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace fj::core {
namespace {

cv::Mat toCv(const Eigen::MatrixXd& m) {
  cv::Mat out(static_cast<int>(m.rows()), static_cast<int>(m.cols()), CV_64F);
  for (int r = 0; r < out.rows; ++r)
    for (int c = 0; c < out.cols; ++c) out.at<double>(r, c) = m(r, c);
  return out;
}

template <int R, int C>
Eigen::Matrix<double, R, C> toEigen(const cv::Mat& m) {
  Eigen::Matrix<double, R, C> out;
  for (int r = 0; r < R; ++r)
    for (int c = 0; c < C; ++c) out(r, c) = m.at<double>(r, c);
  return out;
}

Eigen::Vector2d toRectified(const PinholeCamera& raw, const Eigen::Matrix3d& Rr,
                            const Eigen::Matrix<double, 3, 4>& P, const Eigen::Vector2d& px) {
  const Eigen::Vector2d n = raw.pixelToNormalized(px);
  const Eigen::Vector3d v = Rr * Eigen::Vector3d(n.x(), n.y(), 1.0);
  return {P(0, 0) * v.x() / v.z() + P(0, 2), P(1, 1) * v.y() / v.z() + P(1, 2)};
}

Eigen::Vector2d fromRectified(const PinholeCamera& raw, const Eigen::Matrix3d& Rr,
                              const Eigen::Matrix<double, 3, 4>& P, const Eigen::Vector2d& px) {
  const Eigen::Vector3d v = Rr.transpose() * Eigen::Vector3d((px.x() - P(0, 2)) / P(0, 0),
                                                             (px.y() - P(1, 2)) / P(1, 1), 1.0);
  const Eigen::Vector2d d = raw.distortNormalized({v.x() / v.z(), v.y() / v.z()});
  return {raw.fx * d.x() + raw.cx, raw.fy * d.y() + raw.cy};
}

}  // namespace

StereoRectification StereoRectification::compute(const StereoCalibration& calibration) {
  calibration.check("calibration");
  StereoRectification r;
  r.raw_left_ = calibration.left;
  r.raw_right_ = calibration.right;
  r.image_size = calibration.left.image_size;
  const cv::Mat K1(calibration.left.cameraMatrixCv()), D1(calibration.left.distCoeffsCv());
  const cv::Mat K2(calibration.right.cameraMatrixCv()), D2(calibration.right.distCoeffsCv());
  // The rotations of cv::stereoRectify (Bouguet: each camera turned by half the relative rotation,
  // then both onto the baseline). Its projection matrices are not used: with a common principal
  // point every pixel stays valid only by zooming in (alpha 0: about 20 % for the 3 degree
  // convergence of the default rig, cutting off hands near the image edges) or by leaving invalid
  // bands. Instead the rectified focal length is the raw cameras' mean and each camera keeps its
  // own principal point along the baseline, placed so that its raw optical axis stays at the image
  // centre: hardly any pixel is lost, and the disparity offset cx1 - cx2 is carried by P2.
  cv::Mat R1, R2, P1, P2, Q;
  cv::stereoRectify(K1, D1, K2, D2, r.image_size, toCv(calibration.R), toCv(calibration.T), R1, R2,
                    P1, P2, Q, cv::CALIB_ZERO_DISPARITY, -1.0);
  r.R1 = toEigen<3, 3>(R1);
  r.R2 = toEigen<3, 3>(R2);
  Eigen::Vector3d shift = r.R2 * calibration.T;  // right rectified = left rectified + shift
  r.vertical = std::abs(shift.y()) > std::abs(shift.x());
  // The other components are zero up to rounding (~1e-13 mm): make them exactly so.
  shift = r.vertical ? Eigen::Vector3d(0.0, shift.y(), 0.0) : Eigen::Vector3d(shift.x(), 0.0, 0.0);
  const double f = 0.25 * (calibration.left.fx + calibration.left.fy + calibration.right.fx +
                           calibration.right.fy);
  const Eigen::Vector2d centre(0.5 * (r.image_size.width - 1), 0.5 * (r.image_size.height - 1));
  auto axisAt = [&](const Eigen::Matrix3d& Rr) {  // where the raw optical axis lands, px offsets
    const Eigen::Vector3d v = Rr * Eigen::Vector3d::UnitZ();
    return Eigen::Vector2d(centre.x() - f * v.x() / v.z(), centre.y() - f * v.y() / v.z());
  };
  const Eigen::Vector2d c1 = axisAt(r.R1), c2 = axisAt(r.R2);
  Eigen::Vector2d p1 = c1, p2 = c2;
  if (!r.vertical)
    p1.y() = p2.y() = 0.5 * (c1.y() + c2.y());
  else
    p1.x() = p2.x() = 0.5 * (c1.x() + c2.x());
  r.P1 << f, 0.0, p1.x(), 0.0, 0.0, f, p1.y(), 0.0, 0.0, 0.0, 1.0, 0.0;
  r.P2 << f, 0.0, p2.x(), f * shift.x(), 0.0, f, p2.y(), f * shift.y(), 0.0, 0.0, 1.0, 0.0;
  // Q maps (x, y, disparity, 1) of the left rectified image to homogeneous left rectified 3D
  // coordinates (as cv::stereoRectify defines it, with the principal-point offset).
  r.Q.setZero();
  if (!r.vertical) {
    r.Q << 1.0, 0.0, 0.0, -p1.x(), 0.0, 1.0, 0.0, -p1.y(), 0.0, 0.0, 0.0, f, 0.0, 0.0,
        -1.0 / shift.x(), (p1.x() - p2.x()) / shift.x();
  } else {
    r.Q << 1.0, 0.0, 0.0, -p1.x(), 0.0, 1.0, 0.0, -p1.y(), 0.0, 0.0, 0.0, f, 0.0, 0.0,
        -1.0 / shift.y(), (p1.y() - p2.y()) / shift.y();
  }
  cv::initUndistortRectifyMap(K1, D1, R1, toCv(r.P1), r.image_size, CV_16SC2, r.left_map1,
                              r.left_map2);
  cv::initUndistortRectifyMap(K2, D2, R2, toCv(r.P2), r.image_size, CV_16SC2, r.right_map1,
                              r.right_map2);

  auto rectified = [&](const Eigen::Matrix<double, 3, 4>& P, const Eigen::Vector3d& offset) {
    PinholeCamera c;
    c.image_size = r.image_size;
    c.fx = P(0, 0);
    c.fy = P(1, 1);
    c.cx = P(0, 2);
    c.cy = P(1, 2);
    c.R = r.R1 * calibration.left.R;
    c.t = r.R1 * calibration.left.t + offset;
    return c;
  };
  r.left = rectified(r.P1, Eigen::Vector3d::Zero());
  r.right = rectified(r.P2, Eigen::Vector3d(shift.x(), shift.y(), 0.0));
  return r;
}

cv::Mat StereoRectification::rectifyLeft(const cv::Mat& raw) const {
  cv::Mat out;
  cv::remap(raw, out, left_map1, left_map2, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  return out;
}

cv::Mat StereoRectification::rectifyRight(const cv::Mat& raw) const {
  cv::Mat out;
  cv::remap(raw, out, right_map1, right_map2, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  return out;
}

Eigen::Vector2d StereoRectification::leftToRectified(const Eigen::Vector2d& raw_px) const {
  return toRectified(raw_left_, R1, P1, raw_px);
}
Eigen::Vector2d StereoRectification::rightToRectified(const Eigen::Vector2d& raw_px) const {
  return toRectified(raw_right_, R2, P2, raw_px);
}
Eigen::Vector2d StereoRectification::leftFromRectified(const Eigen::Vector2d& rect_px) const {
  return fromRectified(raw_left_, R1, P1, rect_px);
}
Eigen::Vector2d StereoRectification::rightFromRectified(const Eigen::Vector2d& rect_px) const {
  return fromRectified(raw_right_, R2, P2, rect_px);
}

double StereoRectification::baselineMm() const {
  return std::hypot(P2(0, 3) / P2(0, 0), P2(1, 3) / P2(1, 1));
}

}  // namespace fj::core
