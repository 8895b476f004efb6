#include "synth/stereo.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

#include "detector/errors.h"
#include "synth/renderer.h"

#ifdef FJ_HAVE_ARUCO
#include <opencv2/aruco/charuco.hpp>
#endif

namespace fj::core {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// A board pattern: grey level (0..1 reflectance) at board coordinates (mm).
struct Pattern {
  BoardKind kind = BoardKind::Chessboard;
  double square = 25.0;
  Eigen::Vector2d lo, hi;  // printed area incl. the white margin, board mm
  cv::Mat texture;         // ChArUco: CV_8U drawing, tex_mm per texel
  Eigen::Vector2d tex_origin = Eigen::Vector2d::Zero();  // drawing mm of the board origin
  double tex_mm = 0.125;
  std::vector<Eigen::Vector2d> corners;  // board mm

  // Class of the pattern cell at (x, y) (for deciding where to supersample) and its reflectance.
  int cell(double x, double y) const {
    if (x < lo.x() || y < lo.y() || x > hi.x() || y > hi.y()) return -1;
    if (kind == BoardKind::Chessboard) {
      const int sx = static_cast<int>(std::floor(x / square)) + 1;
      const int sy = static_cast<int>(std::floor(y / square)) + 1;
      if (sx < 0 || sy < 0 || sx > 9 || sy > 6) return 0;  // white margin
      return 1 + sx + 16 * sy;
    }
    const int tx = static_cast<int>(std::floor((x + tex_origin.x()) / tex_mm / 4.0));
    const int ty = static_cast<int>(std::floor((tex_origin.y() - y) / tex_mm / 4.0));
    return 1 + tx + 4096 * ty;
  }
  float reflectance(double x, double y) const {
    if (x < lo.x() || y < lo.y() || x > hi.x() || y > hi.y()) return -1.0f;
    if (kind == BoardKind::Chessboard) {
      const int sx = static_cast<int>(std::floor(x / square)) + 1;
      const int sy = static_cast<int>(std::floor(y / square)) + 1;
      if (sx < 0 || sy < 0 || sx > 9 || sy > 6) return 0.86f;
      return (sx + sy) % 2 == 0 ? 0.09f : 0.86f;
    }
    // Texel (tx, ty) of the drawing covers board x in [tx, tx + 1) * tex_mm - origin.x and board
    // y in (origin.y - (ty + 1) * tex_mm, origin.y - ty * tex_mm].
    const int tx = static_cast<int>(std::floor((x + tex_origin.x()) / tex_mm));
    const int ty = static_cast<int>(std::floor((tex_origin.y() - y) / tex_mm));
    if (tx < 0 || ty < 0 || tx >= texture.cols || ty >= texture.rows) return 0.86f;
    return texture.at<std::uint8_t>(ty, tx) > 127 ? 0.86f : 0.09f;
  }
};

Pattern chessboardPattern() {
  Pattern p;
  p.kind = BoardKind::Chessboard;
  const double margin = 15.0;
  p.lo = {-25.0 - margin, -25.0 - margin};
  p.hi = {225.0 + margin, 150.0 + margin};
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 9; ++i) p.corners.emplace_back(25.0 * i, 25.0 * j);
  return p;
}

#ifdef FJ_HAVE_ARUCO
Pattern charucoPattern() {
  Pattern p;
  p.kind = BoardKind::Charuco;
  auto dict = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
  auto board = cv::aruco::CharucoBoard::create(10, 7, 25.0f, 18.0f, dict);
  const double px_per_mm = 8.0;
  cv::Mat img;
  board->draw(cv::Size(static_cast<int>(250 * px_per_mm), static_cast<int>(175 * px_per_mm)), img,
              0, 1);
  p.texture = img;
  p.tex_mm = 1.0 / px_per_mm;
  // OpenCV's ChArUco object points are the drawing's coordinates (mm, x right, y down, z into the
  // board). The board frame here has its origin at ChArUco corner 0, x along the drawing's x, y
  // against the drawing's y and z out of the printed face (a rotation of 180 deg about x from
  // OpenCV's frame), like the chessboard's, so the camera above sees the print unmirrored.
  const cv::Point3f c0 = board->chessboardCorners.front();
  for (const cv::Point3f& c : board->chessboardCorners)
    p.corners.emplace_back(c.x - c0.x, c0.y - c.y);
  p.tex_origin = {c0.x, c0.y};
  p.lo = {-c0.x - 15.0, c0.y - 175.0 - 15.0};
  p.hi = {250.0 - c0.x + 15.0, c0.y + 15.0};
  return p;
}
#endif

}  // namespace

bool charucoAvailable() {
#ifdef FJ_HAVE_ARUCO
  return true;
#else
  return false;
#endif
}

StereoCalibration defaultStereoCalibration(cv::Size size) {
  const double s = size.width / 1024.0;
  const double f = 1536.0 * s;
  const double cx = (size.width - 1) * 0.5, cy = (size.height - 1) * 0.5;
  PlumbBob dl{-0.082, 0.061, 0.00045, -0.00031, -0.012};
  PlumbBob dr{-0.079, 0.057, -0.00028, 0.00052, -0.010};
  const double toe = std::tan(3.0 * kDeg) * 600.0;
  const PinholeCamera left =
      PinholeCamera::lookAt(size, f, f * 1.0006, cx + 3.2 * s, cy - 2.1 * s, dl,
                            {-60.0, 0.0, 600.0}, {-60.0 + toe, 0.0, 0.0}, {1.0, 0.0015, 0.0});
  const PinholeCamera right =
      PinholeCamera::lookAt(size, f * 0.9972, f * 0.9978, cx - 2.6 * s, cy + 1.7 * s, dr,
                            {60.0, 0.4, 600.8}, {60.0 - toe, 0.0, 0.0}, {1.0, -0.0035, 0.0});
  // Robot base: beside the table's far edge, its x axis pointing across the table.
  Eigen::Matrix4d table_to_robot = Eigen::Matrix4d::Identity();
  table_to_robot.topLeftCorner<3, 3>() =
      Eigen::AngleAxisd(-0.5 * std::numbers::pi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  table_to_robot.topRightCorner<3, 1>() = Eigen::Vector3d(-350.0, 20.0, -45.0);
  return StereoCalibration::fromCameras(left, right, table_to_robot);
}

struct StereoGenerator::Scene {
  CameraRays left, right;
  TableScene table;
  cv::Mat albedo_left, albedo_right, light_left, light_right;
  cv::Mat clean_left, clean_right;
};

StereoGenerator::StereoGenerator(const SynthOptions& options,
                                 const std::optional<StereoCalibration>& calibration)
    : options_(options) {
  options_.camera.reset();
  options_.check();
  calibration_ = calibration ? *calibration : defaultStereoCalibration(options_.image_size);
  calibration_.check("stereo calibration");
  if (calibration_.left.image_size != options_.image_size)
    throw Error(ErrorCode::InvalidOptions, "image_size",
                "differs from the stereo calibration's image size");
  auto s = std::make_shared<Scene>();
  s->left = CameraRays::build(calibration_.left);
  s->right = CameraRays::build(calibration_.right);
  Rng rng(options_.seed, 0x57e7e0ull);
  const bool dark = rng.bernoulli(0.5);
  const TableKind kind = options_.table == TableChoice::Dark    ? TableKind::Dark
                         : options_.table == TableChoice::Light ? TableKind::Light
                         : dark                                 ? TableKind::Dark
                                                                : TableKind::Light;
  Eigen::Vector2d lo1, hi1, lo2, hi2;
  viewFootprint(s->left, lo1, hi1);
  viewFootprint(s->right, lo2, hi2);
  s->table = makeTableScene(rng, kind, lo1.cwiseMin(lo2) - Eigen::Vector2d(10, 10),
                            hi1.cwiseMax(hi2) + Eigen::Vector2d(10, 10),
                            pixelFootprintMm(calibration_.left));
  s->albedo_left = tableAlbedo(s->table, s->left);
  s->albedo_right = tableAlbedo(s->table, s->right);
  s->light_left = lightField(s->table, s->left);
  s->light_right = lightField(s->table, s->right);
  s->clean_left = lit(s->albedo_left, s->light_left);
  s->clean_right = lit(s->albedo_right, s->light_right);
  background_left_ = finishImage(s->clean_left, options_.noise_sigma, rng.next64());
  background_right_ = finishImage(s->clean_right, options_.noise_sigma, rng.next64());
  scene_ = s;
}

TableKind StereoGenerator::table() const {
  return scene_->table.kind;
}

StereoFrame StereoGenerator::render(const HandModel& hand, const HandPose& pose,
                                    std::int64_t noise_index) const {
  const Scene& s = *scene_;
  const double cell = kFieldCellPerPixel * pixelFootprintMm(calibration_.left);
  const HeightField field = visibleHeightField(hand, pose, {&s.left, &s.right}, cell);
  const ShadowMap shadow =
      buildShadowMap(field, pose.dirToLocal(s.table.shading.light_table), s.table.shadow_strength,
                     s.table.ao_strength, s.table.penumbra_mm);
  ShadingOptions shading = s.table.shading;
  shading.supersampling = options_.supersampling;
  Rng noise(options_.seed, streamId(noise_index, RngStream::Noise));
  StereoFrame f;
  const HandLayer ll = renderHand(field, shadow, s.left, pose, shading);
  f.left =
      finishImage(composite(s.albedo_left, s.light_left, ll), options_.noise_sigma, noise.next64());
  f.left_part = ll.part;
  f.left_view = measureView(hand, pose, calibration_.left, ll);
  const HandLayer lr = renderHand(field, shadow, s.right, pose, shading);
  f.right = finishImage(composite(s.albedo_right, s.light_right, lr), options_.noise_sigma,
                        noise.next64());
  f.right_part = lr.part;
  f.right_view = measureView(hand, pose, calibration_.right, lr);
  f.truth.side = hand.side;
  f.truth.table = s.table.kind;
  f.truth.hand_length_mm = hand.hand_length_mm;
  f.truth.finger_width_mm = hand.finger_width_mm;
  f.truth.pose = pose;
  f.truth.touching = hand.touching;
  f.truth.view = f.left_view;
  return f;
}

StereoFrame StereoGenerator::pair(int index) const {
  Rng hand_rng(options_.seed, streamId(index, RngStream::Hand));
  const HandModel hand = sampleHand(hand_rng, options_.hand);
  Rng place_rng(options_.seed, streamId(index, RngStream::Place));
  const HandPose pose = placeHand(place_rng, hand, {&scene_->left, &scene_->right}, false);
  return render(hand, pose, index);
}

StereoFrame StereoGenerator::stillPair(int index, double fps) const {
  Rng hand_rng(options_.seed, streamId(0, RngStream::Hand));
  const HandModel hand = sampleHand(hand_rng, options_.hand);
  Rng place_rng(options_.seed, streamId(0, RngStream::Place));
  HandPose pose = placeHand(place_rng, hand, {&scene_->left, &scene_->right}, false);
  // Sub-millimetre tremor, smooth in time.
  const double t = index / fps;
  Rng phase_rng(options_.seed, 0x7e3e0ull);
  double dx = 0, dy = 0;
  for (double freq : {4.3, 6.1, 8.7}) {
    dx += 0.05 * std::sin(2 * std::numbers::pi * freq * t + phase_rng.uniform(0, 6.283));
    dy += 0.05 * std::sin(2 * std::numbers::pi * freq * t + phase_rng.uniform(0, 6.283));
  }
  pose.x_mm += dx;
  pose.y_mm += dy;
  return render(hand, pose, 1000000 + index);
}

BoardView StereoGenerator::board(int index, BoardKind kind) const {
  Pattern pattern;
  if (kind == BoardKind::Charuco) {
#ifdef FJ_HAVE_ARUCO
    pattern = charucoPattern();
#else
    throw Error(ErrorCode::InvalidOptions, "board",
                "ChArUco boards need OpenCV's aruco module, which this build lacks");
#endif
  } else {
    pattern = chessboardPattern();
  }
  const Scene& s = *scene_;
  Rng rng(options_.seed, streamId(index, RngStream::Board));
  BoardView view;
  view.kind = kind;
  const std::array<Eigen::Vector2d, 4> outline = {
      pattern.lo, Eigen::Vector2d(pattern.hi.x(), pattern.lo.y()), pattern.hi,
      Eigen::Vector2d(pattern.lo.x(), pattern.hi.y())};
  const Eigen::Vector2d centre_b = 0.5 * (pattern.lo + pattern.hi);
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  for (int attempt = 0; attempt < 500; ++attempt) {
    const double tilt = rng.uniform(0.0, 32.0) * kDeg,
                 axis = rng.uniform(0.0, 2 * std::numbers::pi);
    const double yaw = rng.uniform(-25.0, 25.0) * kDeg;
    const Eigen::Matrix3d R =
        (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(tilt, Eigen::Vector3d(std::cos(axis), std::sin(axis), 0.0)))
            .toRotationMatrix();
    const Eigen::Vector3d c(rng.uniform(-45.0, 45.0), rng.uniform(-35.0, 35.0),
                            rng.uniform(40.0, 170.0));
    T.topLeftCorner<3, 3>() = R;
    T.topRightCorner<3, 1>() = c - R * Eigen::Vector3d(centre_b.x(), centre_b.y(), 0.0);
    bool ok = true;
    for (const PinholeCamera* cam : {&calibration_.left, &calibration_.right})
      for (const auto& p : outline) {
        const Eigen::Vector3d q = transformPoint(T, Eigen::Vector3d(p.x(), p.y(), 0.0));
        const auto px = cam->project(q);
        ok = ok && px && px->x() > 8 && px->y() > 8 && px->x() < cam->image_size.width - 9 &&
             px->y() < cam->image_size.height - 9;
      }
    if (ok && attempt > 0) break;
  }
  view.board_to_table = T;
  const Eigen::Matrix3d R = T.topLeftCorner<3, 3>();
  const Eigen::Vector3d t = T.topRightCorner<3, 1>();
  const Eigen::Vector3d normal = R.col(2);
  const double shade = 0.62 + 0.38 * std::max(0.0, normal.dot(s.table.shading.light_table));
  for (const auto& c : pattern.corners) {
    view.corners_table.push_back(R * Eigen::Vector3d(c.x(), c.y(), 0.0) + t);
    view.corners_left.push_back(*calibration_.left.project(view.corners_table.back()));
    view.corners_right.push_back(*calibration_.right.project(view.corners_table.back()));
  }
  // Render: each pixel's ray meets the board plane; pixels whose corners see different pattern
  // cells are supersampled 4x4.
  auto renderView = [&](const CameraRays& rays, const cv::Mat& clean, const cv::Mat& light,
                        std::uint64_t noise_seed) {
    const PinholeCamera& cam = rays.camera;
    const Eigen::Vector3d C = cam.centre();
    const Eigen::Matrix3d Rt = cam.R.transpose();
    const Eigen::Vector3d Cb = R.transpose() * (C - t);  // camera centre in board coordinates
    const Eigen::Matrix3d M = R.transpose() * Rt;        // normalised ray -> board direction
    const int W = cam.image_size.width, H = cam.image_size.height;
    auto boardAt = [&](double xn, double yn, double& bx, double& by) {
      const Eigen::Vector3d d = M * Eigen::Vector3d(xn, yn, 1.0);
      if (std::abs(d.z()) < 1e-12) return false;
      const double k = -Cb.z() / d.z();
      if (k <= 0) return false;
      bx = Cb.x() + k * d.x();
      by = Cb.y() + k * d.y();
      return true;
    };
    auto normalizedAt = [&](double fu, double fv) {
      const double cu = std::clamp(fu, 0.0, W - 1.001), cv_ = std::clamp(fv, 0.0, H - 1.001);
      const int u0 = static_cast<int>(cu), v0 = static_cast<int>(cv_);
      const double tu = fu - u0, tv = fv - v0;
      const cv::Vec2f a = rays.normalized.at<cv::Vec2f>(v0, u0);
      const cv::Vec2f b = rays.normalized.at<cv::Vec2f>(v0, u0 + 1);
      const cv::Vec2f c = rays.normalized.at<cv::Vec2f>(v0 + 1, u0);
      const cv::Vec2f e = rays.normalized.at<cv::Vec2f>(v0 + 1, u0 + 1);
      return Eigen::Vector2d(
          (a[0] + (b[0] - a[0]) * tu) * (1 - tv) + (c[0] + (e[0] - c[0]) * tu) * tv,
          (a[1] + (b[1] - a[1]) * tu) * (1 - tv) + (c[1] + (e[1] - c[1]) * tu) * tv);
    };
    // Pattern cell at every pixel corner.
    cv::Mat cells(H + 1, W + 1, CV_32S);
    for (int v = 0; v <= H; ++v)
      for (int u = 0; u <= W; ++u) {
        const Eigen::Vector2d n = normalizedAt(u - 0.5, v - 0.5);
        double bx, by;
        cells.at<int>(v, u) = boardAt(n.x(), n.y(), bx, by) ? pattern.cell(bx, by) : -1;
      }
    cv::Mat out = clean.clone();
    const float board_white = 232.0f * static_cast<float>(shade);
    for (int v = 0; v < H; ++v) {
      cv::Vec3f* O = out.ptr<cv::Vec3f>(v);
      const float* L = light.ptr<float>(v);
      for (int u = 0; u < W; ++u) {
        const int c00 = cells.at<int>(v, u), c10 = cells.at<int>(v, u + 1);
        const int c01 = cells.at<int>(v + 1, u), c11 = cells.at<int>(v + 1, u + 1);
        if (c00 == -1 && c10 == -1 && c01 == -1 && c11 == -1) continue;
        const int n = (c00 == c10 && c00 == c01 && c00 == c11) ? 1 : 4;
        cv::Vec3f sum(0, 0, 0);
        for (int j = 0; j < n; ++j)
          for (int i = 0; i < n; ++i) {
            const double fu = n == 1 ? u : u + (i + 0.5) / n - 0.5;
            const double fv = n == 1 ? v : v + (j + 0.5) / n - 0.5;
            const Eigen::Vector2d q = normalizedAt(fu, fv);
            double bx, by;
            const float refl = boardAt(q.x(), q.y(), bx, by) ? pattern.reflectance(bx, by) : -1.0f;
            if (refl < 0.0f)
              sum += O[u];
            else
              sum += cv::Vec3f(1.0f, 1.0f, 1.0f) * (refl * board_white * L[u]);
          }
        O[u] = sum * (1.0f / static_cast<float>(n * n));
      }
    }
    return finishImage(out, options_.noise_sigma, noise_seed);
  };
  view.left = renderView(s.left, s.clean_left, s.light_left, rng.next64());
  view.right = renderView(s.right, s.clean_right, s.light_right, rng.next64());
  return view;
}

}  // namespace fj::core
