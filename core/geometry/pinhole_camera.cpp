#include "geometry/pinhole_camera.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "detector/errors.h"
#include "detector/image_io.h"

namespace fj::core {

Eigen::Matrix3d PinholeCamera::K() const {
  Eigen::Matrix3d k;
  k << fx, 0.0, cx, 0.0, fy, cy, 0.0, 0.0, 1.0;
  return k;
}

cv::Matx33d PinholeCamera::cameraMatrixCv() const {
  return {fx, 0.0, cx, 0.0, fy, cy, 0.0, 0.0, 1.0};
}

cv::Matx<double, 1, 5> PinholeCamera::distCoeffsCv() const {
  return {distortion.k1, distortion.k2, distortion.p1, distortion.p2, distortion.k3};
}

Eigen::Matrix4d PinholeCamera::tableToCamera() const {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() = R;
  T.topRightCorner<3, 1>() = t;
  return T;
}

void PinholeCamera::setTableToCamera(const Eigen::Matrix4d& T) {
  R = T.topLeftCorner<3, 3>();
  t = T.topRightCorner<3, 1>();
}

Eigen::Vector2d PinholeCamera::distortNormalized(const Eigen::Vector2d& xy) const {
  const double x = xy.x(), y = xy.y();
  const double r2 = x * x + y * y;
  const double radial = 1.0 + r2 * (distortion.k1 + r2 * (distortion.k2 + r2 * distortion.k3));
  const double xd = x * radial + 2.0 * distortion.p1 * x * y + distortion.p2 * (r2 + 2.0 * x * x);
  const double yd = y * radial + distortion.p1 * (r2 + 2.0 * y * y) + 2.0 * distortion.p2 * x * y;
  return {xd, yd};
}

Eigen::Vector2d PinholeCamera::undistortNormalized(const Eigen::Vector2d& target) const {
  if (distortion.isZero()) return target;
  const double k1 = distortion.k1, k2 = distortion.k2, k3 = distortion.k3;
  const double p1 = distortion.p1, p2 = distortion.p2;
  Eigen::Vector2d p = target;
  for (int it = 0; it < 60; ++it) {
    const double x = p.x(), y = p.y();
    const double r2 = x * x + y * y;
    const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
    const double dradial = k1 + r2 * (2.0 * k2 + 3.0 * k3 * r2);  // d radial / d r2
    const Eigen::Vector2d f = distortNormalized(p) - target;
    if (f.cwiseAbs().maxCoeff() < 1e-15) break;
    Eigen::Matrix2d J;
    J(0, 0) = radial + 2.0 * x * x * dradial + 2.0 * p1 * y + 6.0 * p2 * x;
    J(0, 1) = 2.0 * x * y * dradial + 2.0 * p1 * x + 2.0 * p2 * y;
    J(1, 0) = 2.0 * x * y * dradial + 2.0 * p1 * x + 2.0 * p2 * y;
    J(1, 1) = radial + 2.0 * y * y * dradial + 6.0 * p1 * y + 2.0 * p2 * x;
    const double det = J.determinant();
    if (!std::isfinite(det) || std::abs(det) < 1e-12) break;
    const Eigen::Vector2d step = J.inverse() * f;
    p -= step;
    if (step.cwiseAbs().maxCoeff() < 1e-16) break;
  }
  return p;
}

std::optional<Eigen::Vector2d> PinholeCamera::project(const Eigen::Vector3d& p_table) const {
  const Eigen::Vector3d c = toCamera(p_table);
  if (!(c.z() > 1e-9)) return std::nullopt;
  const Eigen::Vector2d d = distortNormalized({c.x() / c.z(), c.y() / c.z()});
  return Eigen::Vector2d(fx * d.x() + cx, fy * d.y() + cy);
}

std::optional<Eigen::Vector2d> PinholeCamera::projectUndistorted(
    const Eigen::Vector3d& p_table) const {
  const Eigen::Vector3d c = toCamera(p_table);
  if (!(c.z() > 1e-9)) return std::nullopt;
  return Eigen::Vector2d(fx * c.x() / c.z() + cx, fy * c.y() / c.z() + cy);
}

Eigen::Vector2d PinholeCamera::pixelToNormalized(const Eigen::Vector2d& px) const {
  return undistortNormalized({(px.x() - cx) / fx, (px.y() - cy) / fy});
}

namespace {
Ray rayFromNormalized(const PinholeCamera& cam, const Eigen::Vector2d& n) {
  Ray ray;
  ray.origin = cam.centre();
  ray.direction = (cam.R.transpose() * Eigen::Vector3d(n.x(), n.y(), 1.0)).normalized();
  return ray;
}
}  // namespace

Ray PinholeCamera::backProject(const Eigen::Vector2d& px) const {
  return rayFromNormalized(*this, pixelToNormalized(px));
}

Ray PinholeCamera::backProjectUndistorted(const Eigen::Vector2d& px) const {
  return rayFromNormalized(*this, {(px.x() - cx) / fx, (px.y() - cy) / fy});
}

std::optional<Eigen::Vector3d> PinholeCamera::intersectTable(const Eigen::Vector2d& px,
                                                             double height_mm) const {
  const Ray ray = backProject(px);
  if (std::abs(ray.direction.z()) < 1e-12) return std::nullopt;
  const double s = (height_mm - ray.origin.z()) / ray.direction.z();
  if (!(s > 0.0)) return std::nullopt;
  Eigen::Vector3d p = ray.at(s);
  p.z() = height_mm;
  return p;
}

double orthonormalityError(const Eigen::Matrix3d& R) {
  return (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
}

bool isRotation(const Eigen::Matrix3d& R, double tolerance) {
  return R.allFinite() && orthonormalityError(R) <= tolerance && R.determinant() > 0.0;
}

void PinholeCamera::check(const std::string& subject, const std::string& key_prefix) const {
  auto fail = [&](const std::string& key, const std::string& why) {
    throw Error(ErrorCode::InvalidCalibration, subject, "key '" + key_prefix + key + "': " + why);
  };
  auto num = [](double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  };
  if (image_size.width <= 0) fail("image_width", "must be positive, is " + num(image_size.width));
  if (image_size.height <= 0)
    fail("image_height", "must be positive, is " + num(image_size.height));
  if (image_size.width > kMaxImageSide)
    fail("image_width", "must be at most " + num(kMaxImageSide) +
                            " px (the largest image the detector reads), is " +
                            num(image_size.width));
  if (image_size.height > kMaxImageSide)
    fail("image_height", "must be at most " + num(kMaxImageSide) +
                             " px (the largest image the detector reads), is " +
                             num(image_size.height));
  if (!std::isfinite(fx) || !std::isfinite(fy) || !std::isfinite(cx) || !std::isfinite(cy))
    fail("camera_matrix", "contains a non-finite number");
  if (!(fx > 0.0)) fail("camera_matrix", "focal length fx = " + num(fx) + " must be positive");
  if (!(fy > 0.0)) fail("camera_matrix", "focal length fy = " + num(fy) + " must be positive");
  // From a fisheye's (about a third of the image width) to a long telephoto's: outside that the
  // numbers are not a camera's (a unit mix-up, a hand-edited file).
  const double side = std::max(image_size.width, image_size.height);
  for (const auto& [name, f] : {std::pair{"fx", fx}, std::pair{"fy", fy}})
    if (f < 0.05 * side || f > 100.0 * side)
      fail("camera_matrix", std::string("focal length ") + name + " = " + num(f) +
                                " px is implausible for a " + num(image_size.width) + "x" +
                                num(image_size.height) + " image (expected " + num(0.05 * side) +
                                " to " + num(100.0 * side) + " px)");
  if (cx < -0.5 || cx > image_size.width - 0.5 || cy < -0.5 || cy > image_size.height - 0.5)
    fail("camera_matrix", "principal point (" + num(cx) + ", " + num(cy) +
                              ") px lies outside the " + num(image_size.width) + "x" +
                              num(image_size.height) + " image");
  const double d[5] = {distortion.k1, distortion.k2, distortion.p1, distortion.p2, distortion.k3};
  for (double v : d)
    if (!std::isfinite(v)) fail("distortion_coefficients", "contains a non-finite number");
  if (!R.allFinite() || !t.allFinite()) fail("pose", "contains a non-finite number");
  if (!isRotation(R))
    fail("pose", "rotation is not orthonormal with determinant +1 (|R^T R - I| = " +
                     num(orthonormalityError(R)) + ", det = " + num(R.determinant()) + ")");
}

PinholeCamera PinholeCamera::lookAt(cv::Size size, double fx, double fy, double cx, double cy,
                                    const PlumbBob& distortion, const Eigen::Vector3d& eye,
                                    const Eigen::Vector3d& target,
                                    const Eigen::Vector3d& right_hint) {
  PinholeCamera cam;
  cam.image_size = size;
  cam.fx = fx;
  cam.fy = fy;
  cam.cx = cx;
  cam.cy = cy;
  cam.distortion = distortion;
  const Eigen::Vector3d z = (target - eye).normalized();
  Eigen::Vector3d x = (right_hint - right_hint.dot(z) * z).normalized();
  const Eigen::Vector3d y = z.cross(x);
  cam.R.row(0) = x.transpose();
  cam.R.row(1) = y.transpose();
  cam.R.row(2) = z.transpose();
  cam.t = -cam.R * eye;
  return cam;
}

PinholeCamera defaultTopDownCamera(cv::Size size) {
  const double f = 600.0 * size.width / 350.0;
  PlumbBob d;
  d.k1 = -0.045;
  d.k2 = 0.018;
  d.p1 = 0.0004;
  d.p2 = -0.0003;
  return PinholeCamera::lookAt(size, f, f, (size.width - 1) * 0.5, (size.height - 1) * 0.5, d,
                               {0.0, 0.0, 600.0}, {0.0, 0.0, 0.0}, {1.0, 0.0, 0.0});
}

}  // namespace fj::core
