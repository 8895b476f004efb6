#include "stereo/triangulation.h"

#include <Eigen/Dense>
#include <cmath>

namespace fj::core {
namespace {

Eigen::Matrix<double, 3, 4> poseMatrix(const PinholeCamera& c) {
  Eigen::Matrix<double, 3, 4> P;
  P.leftCols<3>() = c.R;
  P.col(3) = c.t;
  return P;
}

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

constexpr double kPi = 3.14159265358979323846;

}  // namespace

std::string_view toString(TriangulationFailure f) {
  switch (f) {
    case TriangulationFailure::None:
      return "none";
    case TriangulationFailure::BehindCamera:
      return "behind_camera";
    case TriangulationFailure::Degenerate:
      return "degenerate";
    case TriangulationFailure::NotFinite:
      return "not_finite";
  }
  return "none";
}

std::optional<Eigen::Vector2d> projectWithJacobian(const PinholeCamera& camera,
                                                   const Eigen::Vector3d& p_table,
                                                   Eigen::Matrix<double, 2, 3>* jacobian) {
  const Eigen::Vector3d c = camera.toCamera(p_table);
  if (!(c.z() > 1e-9)) return std::nullopt;
  const double x = c.x() / c.z(), y = c.y() / c.z();
  const PlumbBob& d = camera.distortion;
  const double r2 = x * x + y * y;
  const double radial = 1.0 + r2 * (d.k1 + r2 * (d.k2 + r2 * d.k3));
  const double dradial = d.k1 + r2 * (2.0 * d.k2 + 3.0 * d.k3 * r2);
  const double xd = x * radial + 2.0 * d.p1 * x * y + d.p2 * (r2 + 2.0 * x * x);
  const double yd = y * radial + d.p1 * (r2 + 2.0 * y * y) + 2.0 * d.p2 * x * y;
  if (jacobian) {
    Eigen::Matrix2d Jd;
    Jd(0, 0) = radial + 2.0 * x * x * dradial + 2.0 * d.p1 * y + 6.0 * d.p2 * x;
    Jd(0, 1) = 2.0 * x * y * dradial + 2.0 * d.p1 * x + 2.0 * d.p2 * y;
    Jd(1, 0) = 2.0 * x * y * dradial + 2.0 * d.p1 * x + 2.0 * d.p2 * y;
    Jd(1, 1) = radial + 2.0 * y * y * dradial + 6.0 * d.p1 * y + 2.0 * d.p2 * x;
    Eigen::Matrix<double, 2, 3> Jn;
    Jn << 1.0 / c.z(), 0.0, -x / c.z(), 0.0, 1.0 / c.z(), -y / c.z();
    const Eigen::Matrix2d F = Eigen::Vector2d(camera.fx, camera.fy).asDiagonal();
    *jacobian = F * Jd * Jn * camera.R;
  }
  return Eigen::Vector2d(camera.fx * xd + camera.cx, camera.fy * yd + camera.cy);
}

std::optional<Eigen::Vector3d> triangulateLinear(const PinholeCamera& a, const Eigen::Vector2d& pa,
                                                 const PinholeCamera& b,
                                                 const Eigen::Vector2d& pb) {
  const Eigen::Vector2d na = a.pixelToNormalized(pa), nb = b.pixelToNormalized(pb);
  // Condition the system: origin between the camera centres, unit = half the baseline.
  const Eigen::Vector3d ca = a.centre(), cb = b.centre();
  const Eigen::Vector3d origin = 0.5 * (ca + cb);
  const double scale = std::max(0.5 * (cb - ca).norm(), 1e-9);
  Eigen::Matrix4d S = Eigen::Matrix4d::Identity();
  S.topLeftCorner<3, 3>() *= scale;
  S.topRightCorner<3, 1>() = origin;
  const Eigen::Matrix<double, 3, 4> Pa = poseMatrix(a) * S, Pb = poseMatrix(b) * S;
  Eigen::Matrix4d A;
  A.row(0) = na.x() * Pa.row(2) - Pa.row(0);
  A.row(1) = na.y() * Pa.row(2) - Pa.row(1);
  A.row(2) = nb.x() * Pb.row(2) - Pb.row(0);
  A.row(3) = nb.y() * Pb.row(2) - Pb.row(1);
  for (int r = 0; r < 4; ++r) A.row(r).normalize();
  if (!A.allFinite()) return std::nullopt;
  const Eigen::JacobiSVD<Eigen::Matrix4d> svd(A, Eigen::ComputeFullV);
  const Eigen::Vector4d X = svd.matrixV().col(3);
  if (std::abs(X(3)) < 1e-12 * X.norm()) return std::nullopt;
  const Eigen::Vector4d Y = S * X;
  return Eigen::Vector3d(Y.head<3>() / Y(3));
}

double epipolarDistancePx(const PinholeCamera& a, const Eigen::Vector2d& pa, const PinholeCamera& b,
                          const Eigen::Vector2d& pb) {
  const Eigen::Matrix3d Rab = b.R * a.R.transpose();
  const Eigen::Vector3d tab = b.t - Rab * a.t;
  const Eigen::Matrix3d E = skew(tab) * Rab;
  const Eigen::Matrix3d F = b.K().inverse().transpose() * E * a.K().inverse();
  const Eigen::Vector2d na = a.pixelToNormalized(pa), nb = b.pixelToNormalized(pb);
  const Eigen::Vector3d ua = a.K() * Eigen::Vector3d(na.x(), na.y(), 1.0);
  const Eigen::Vector3d ub = b.K() * Eigen::Vector3d(nb.x(), nb.y(), 1.0);
  const Eigen::Vector3d lb = F * ua, la = F.transpose() * ub;
  const double db = std::abs(ub.dot(lb)) / std::max(lb.head<2>().norm(), 1e-300);
  const double da = std::abs(ua.dot(la)) / std::max(la.head<2>().norm(), 1e-300);
  return 0.5 * (da + db);
}

Triangulation triangulate(const PinholeCamera& a, const Eigen::Vector2d& pa, const PinholeCamera& b,
                          const Eigen::Vector2d& pb, const TriangulationOptions& options) {
  Triangulation t;
  if (!pa.allFinite() || !pb.allFinite()) {
    t.failure = TriangulationFailure::NotFinite;
    return t;
  }
  const Ray ra = a.backProject(pa), rb = b.backProject(pb);
  const double cosine = std::clamp(ra.direction.dot(rb.direction), -1.0, 1.0);
  t.parallax_deg = std::acos(cosine) * 180.0 / kPi;
  const std::optional<Eigen::Vector3d> linear = triangulateLinear(a, pa, b, pb);
  if (!linear || !linear->allFinite()) {
    t.failure = TriangulationFailure::Degenerate;
    return t;
  }
  t.linear = *linear;
  t.point = *linear;
  if (!(a.toCamera(t.point).z() > 1e-6) || !(b.toCamera(t.point).z() > 1e-6)) {
    t.failure = TriangulationFailure::BehindCamera;
    return t;
  }
  if (t.parallax_deg < options.min_parallax_deg) {
    t.failure = TriangulationFailure::Degenerate;
    return t;
  }

  auto cost = [&](const Eigen::Vector3d& X, Eigen::Vector4d* r, Eigen::Matrix<double, 4, 3>* J) {
    Eigen::Matrix<double, 2, 3> Ja, Jb;
    const auto qa = projectWithJacobian(a, X, J ? &Ja : nullptr);
    const auto qb = projectWithJacobian(b, X, J ? &Jb : nullptr);
    if (!qa || !qb) return std::numeric_limits<double>::infinity();
    if (r) *r << *qa - pa, *qb - pb;
    if (J) *J << Ja, Jb;
    return (*qa - pa).squaredNorm() + (*qb - pb).squaredNorm();
  };
  Eigen::Vector4d r;
  Eigen::Matrix<double, 4, 3> J;
  double current = cost(t.point, &r, &J);
  for (int it = 0; it < options.max_iterations; ++it) {
    const Eigen::Matrix3d H = J.transpose() * J;
    const Eigen::Vector3d g = J.transpose() * r;
    const Eigen::Vector3d step = H.ldlt().solve(-g);
    if (!step.allFinite()) break;
    double lambda = 1.0;
    bool improved = false;
    for (int k = 0; k < 8; ++k, lambda *= 0.5) {
      const Eigen::Vector3d X = t.point + lambda * step;
      const double c = cost(X, nullptr, nullptr);
      if (c < current) {
        t.point = X;
        current = cost(t.point, &r, &J);
        improved = true;
        break;
      }
    }
    ++t.iterations;
    if (!improved || (lambda * step).norm() < 1e-9) break;
  }
  if (!t.point.allFinite()) {
    t.failure = TriangulationFailure::NotFinite;
    return t;
  }
  if (!(a.toCamera(t.point).z() > 1e-6) || !(b.toCamera(t.point).z() > 1e-6)) {
    t.failure = TriangulationFailure::BehindCamera;
    return t;
  }
  t.reprojection_a_px = (*a.project(t.point) - pa).norm();
  t.reprojection_b_px = (*b.project(t.point) - pb).norm();
  return t;
}

}  // namespace fj::core
