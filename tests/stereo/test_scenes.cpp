#include "test_scenes.h"

#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

#if defined(FJ_HAVE_ARUCO)
#include <opencv2/aruco/charuco.hpp>
#endif

namespace fj::test {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct Texture {
  const core::BoardSpec* spec = nullptr;
  cv::Mat charuco;  // CV_8U drawing, kPpm px per mm, origin at the board's outer corner
  static constexpr double kPpm = 8.0;

  // Reflectance in [0, 1] at board mm, or -1 outside the printed sheet.
  float at(double x, double y) const {
    const double s = spec->square_mm;
    const cv::Size squares = spec->type == core::BoardType::Chessboard
                                 ? cv::Size(spec->size.width + 1, spec->size.height + 1)
                                 : spec->size;
    // Squares span [-s, (squares - 1) s]; the white margin one more square around.
    if (x < -2 * s || y < -2 * s || x > squares.width * s || y > squares.height * s) return -1.f;
    if (x < -s || y < -s || x >= (squares.width - 1) * s || y >= (squares.height - 1) * s)
      return 0.85f;
    if (spec->type == core::BoardType::Chessboard) {
      const int i = static_cast<int>(std::floor(x / s)) + 1;
      const int j = static_cast<int>(std::floor(y / s)) + 1;
      return (i + j) % 2 == 0 ? 0.08f : 0.85f;
    }
    const int u = static_cast<int>((x + s) * kPpm), v = static_cast<int>((y + s) * kPpm);
    if (charuco.empty() || u < 0 || v < 0 || u >= charuco.cols || v >= charuco.rows) return 0.85f;
    return charuco.at<std::uint8_t>(v, u) > 127 ? 0.85f : 0.08f;
  }
};

}  // namespace

core::StereoCalibration testRig(cv::Size size) {
  const double f = 1.5 * size.width;
  const core::PlumbBob dl{-0.08, 0.06, 0.00045, -0.00031, -0.012};
  const core::PlumbBob dr{-0.079, 0.057, -0.00028, 0.00052, -0.01};
  const double cx = 0.5 * (size.width - 1), cy = 0.5 * (size.height - 1);
  const auto left =
      core::PinholeCamera::lookAt(size, f, f * 1.0006, cx - 0.8, cy + 1.1, dl, {-60.0, 0.0, 600.0},
                                  {-28.5, 0.0, 0.0}, {1.0, 0.0015, 0.0});
  const auto right =
      core::PinholeCamera::lookAt(size, f * 0.9973, f * 0.9979, cx + 1.3, cy - 0.7, dr,
                                  {60.0, 0.8, 600.5}, {28.5, 0.0, 0.0}, {1.0, -0.002, 0.0});
  Eigen::Matrix4d robot = Eigen::Matrix4d::Identity();
  robot.topLeftCorner<3, 3>() =
      Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  robot.topRightCorner<3, 1>() = Eigen::Vector3d(-350.0, 20.0, -45.0);
  return core::StereoCalibration::fromCameras(left, right, robot);
}

BoardRenderer::BoardRenderer(const core::PinholeCamera& camera, int supersampling)
    : camera_(camera), ss_(supersampling) {
  const cv::Size size(camera.image_size.width * ss_, camera.image_size.height * ss_);
  rays_.create(size, CV_32FC3);
  const Eigen::Matrix3d Rt = camera.R.transpose();
  for (int v = 0; v < size.height; ++v)
    for (int u = 0; u < size.width; ++u) {
      const Eigen::Vector2d px((u + 0.5) / ss_ - 0.5, (v + 0.5) / ss_ - 0.5);
      const Eigen::Vector2d n = camera.pixelToNormalized(px);
      const Eigen::Vector3d d = Rt * Eigen::Vector3d(n.x(), n.y(), 1.0);
      rays_.at<cv::Vec3f>(v, u) = cv::Vec3f(static_cast<float>(d.x()), static_cast<float>(d.y()),
                                            static_cast<float>(d.z()));
    }
}

cv::Mat BoardRenderer::render(const Eigen::Matrix4d& board_to_table, const core::BoardSpec& spec,
                              double noise, unsigned seed) const {
  Texture tex;
  tex.spec = &spec;
#if defined(FJ_HAVE_ARUCO)
  if (spec.type == core::BoardType::Charuco) {
    const auto dict = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
    const auto board = cv::aruco::CharucoBoard::create(spec.size.width, spec.size.height,
                                                       static_cast<float>(spec.square_mm),
                                                       static_cast<float>(spec.marker_mm), dict);
    board->draw(cv::Size(static_cast<int>(spec.size.width * spec.square_mm * Texture::kPpm),
                         static_cast<int>(spec.size.height * spec.square_mm * Texture::kPpm)),
                tex.charuco, 0, 1);
  }
#endif
  const Eigen::Matrix3d R = board_to_table.topLeftCorner<3, 3>();
  const Eigen::Vector3d o = board_to_table.topRightCorner<3, 1>();
  const Eigen::Vector3d n = R.col(2);
  const Eigen::Vector3d C = camera_.centre();
  cv::Mat fine(rays_.size(), CV_32F);
  for (int v = 0; v < rays_.rows; ++v)
    for (int u = 0; u < rays_.cols; ++u) {
      const cv::Vec3f r = rays_.at<cv::Vec3f>(v, u);
      const Eigen::Vector3d d(r[0], r[1], r[2]);
      const double den = n.dot(d);
      float value = 70.f / 255.f;
      if (std::abs(den) > 1e-9) {
        const double s = n.dot(o - C) / den;
        if (s > 0) {
          const Eigen::Vector3d b = R.transpose() * (C + s * d - o);
          const float refl = tex.at(b.x(), b.y());
          if (refl >= 0.f) value = refl;
        }
      }
      fine.at<float>(v, u) = value * 255.f;
    }
  cv::Mat grey;
  cv::resize(fine, grey, camera_.image_size, 0, 0, cv::INTER_AREA);
  cv::GaussianBlur(grey, grey, cv::Size(0, 0), 0.5);
  cv::Mat n_img(grey.size(), CV_32F);
  cv::RNG rng(seed);
  rng.fill(n_img, cv::RNG::NORMAL, 0.0, noise);
  grey += n_img;
  cv::Mat out8;
  grey.convertTo(out8, CV_8U);
  cv::Mat bgr;
  cv::cvtColor(out8, bgr, cv::COLOR_GRAY2BGR);
  return bgr;
}

std::vector<Eigen::Matrix4d> boardPoses(const core::StereoCalibration& rig,
                                        const core::BoardSpec& spec, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  const double s = spec.square_mm;
  const cv::Size squares = spec.type == core::BoardType::Chessboard
                               ? cv::Size(spec.size.width + 1, spec.size.height + 1)
                               : spec.size;
  const Eigen::Vector2d lo(-2 * s, -2 * s), hi(squares.width * s, squares.height * s);
  const Eigen::Vector2d centre = 0.5 * (lo + hi);
  std::vector<Eigen::Matrix4d> poses;
  for (int attempt = 0; attempt < 100000 && static_cast<int>(poses.size()) < count; ++attempt) {
    const double tilt = 35.0 * kDeg * uni(rng), axis = 2 * std::numbers::pi * uni(rng);
    const double yaw = (uni(rng) - 0.5) * 50.0 * kDeg;
    const Eigen::Matrix3d R =
        (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(tilt, Eigen::Vector3d(std::cos(axis), std::sin(axis), 0.0)) *
         Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()))
            .toRotationMatrix();
    const Eigen::Vector3d c((uni(rng) - 0.5) * 80.0, (uni(rng) - 0.5) * 60.0,
                            40.0 + 160.0 * uni(rng));
    Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
    T.topLeftCorner<3, 3>() = R;
    T.topRightCorner<3, 1>() = c - R * Eigen::Vector3d(centre.x(), centre.y(), 0.0);
    bool ok = true;
    for (const core::PinholeCamera* cam : {&rig.left, &rig.right})
      for (const Eigen::Vector2d& p :
           {lo, Eigen::Vector2d(hi.x(), lo.y()), hi, Eigen::Vector2d(lo.x(), hi.y())}) {
        const auto px = cam->project(R * Eigen::Vector3d(p.x(), p.y(), 0.0) + T.block<3, 1>(0, 3));
        ok = ok && px && px->x() > 10 && px->y() > 10 && px->x() < cam->image_size.width - 11 &&
             px->y() < cam->image_size.height - 11;
      }
    if (ok) poses.push_back(T);
  }
  return poses;
}

Eigen::Matrix4d flatBoardPose(double x, double y, double yaw) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  const Eigen::Vector3d bx(std::cos(yaw), std::sin(yaw), 0.0);
  const Eigen::Vector3d by(std::sin(yaw), -std::cos(yaw), 0.0);  // clockwise seen from above
  T.block<3, 1>(0, 0) = bx;
  T.block<3, 1>(0, 1) = by;
  T.block<3, 1>(0, 2) = bx.cross(by);
  T.block<3, 1>(0, 3) = Eigen::Vector3d(x, y, 0.0);
  return T;
}

std::array<Eigen::Vector3d, core::kStereoJointCount> handJoints(double x, double y, double yaw) {
  std::array<Eigen::Vector3d, core::kStereoJointCount> out;
  // Per finger: MCP offset across the palm (mm), fan angle (deg), phalanx lengths MCP-PIP,
  // PIP-DIP, DIP-tip (thumb: MCP-IP, IP-tip).
  struct F {
    double across, fan, l1, l2, l3;
  };
  const std::array<F, 5> fingers = {{{38.0, 45.0, 32.0, 28.0, 0.0},
                                     {22.0, 10.0, 42.0, 25.0, 21.0},
                                     {4.0, 0.0, 46.0, 28.0, 23.0},
                                     {-14.0, -9.0, 43.0, 27.0, 22.0},
                                     {-30.0, -20.0, 34.0, 20.0, 20.0}}};
  const Eigen::Vector2d fwd(std::cos(yaw), std::sin(yaw)), side(-std::sin(yaw), std::cos(yaw));
  std::size_t k = 0;
  for (int f = 0; f < 5; ++f) {
    const F& spec = fingers[static_cast<std::size_t>(f)];
    const double a = yaw + spec.fan * kDeg;
    const Eigen::Vector2d dir(std::cos(a), std::sin(a));
    const Eigen::Vector2d mcp =
        Eigen::Vector2d(x, y) + (f == 0 ? -20.0 : 30.0) * fwd + spec.across * side;
    const Eigen::Vector2d pip = mcp + spec.l1 * dir;
    const Eigen::Vector2d dip = pip + spec.l2 * dir;
    if (f == 0) {
      const Eigen::Vector2d tip = dip;  // thumb: MCP, IP (= pip), tip
      out[k++] = {tip.x(), tip.y(), 7.0};
      out[k++] = {pip.x(), pip.y(), 10.0};
      out[k++] = {mcp.x(), mcp.y(), 12.0};
      continue;
    }
    const Eigen::Vector2d tip = dip + spec.l3 * dir;
    out[k++] = {tip.x(), tip.y(), 6.0};
    out[k++] = {dip.x(), dip.y(), 8.0};
    out[k++] = {pip.x(), pip.y(), 10.0};
    out[k++] = {mcp.x(), mcp.y(), 11.5};
  }
  return out;
}

core::DetectionResult detectionOf(
    const std::array<Eigen::Vector3d, core::kStereoJointCount>& joints,
    const core::PinholeCamera& camera, core::Handedness hand) {
  core::DetectionResult r;
  r.status = core::Status::Detected;
  r.image_size = camera.image_size;
  r.hand = hand;
  const auto& ids = core::stereoJointIds();
  for (std::size_t i = 0; i < ids.size(); ++i) {
    core::FingerResult& f = r.fingers[static_cast<std::size_t>(core::idx(ids[i].finger))];
    core::Keypoint& k = const_cast<core::Keypoint&>(f.joint(ids[i].kind));
    const auto px = camera.project(joints[i]);
    k.valid = px.has_value();
    if (px) k.pos = cv::Point2f(static_cast<float>(px->x()), static_cast<float>(px->y()));
    k.confidence = 1.f;
  }
  for (core::FingerResult& f : r.fingers) {
    const cv::Point2f d = f.tip.pos - f.mcp.pos;
    const float len = std::hypot(d.x, d.y);
    f.direction = len > 0 ? d * (1.f / len) : cv::Point2f(1.f, 0.f);
    f.base = f.mcp.pos;
    f.length_px = len;
    f.width_px = static_cast<float>(16.0 * camera.fx / camera.toCamera(joints[5]).z());
  }
  r.finger_width_px = r.fingers[2].width_px;
  return r;
}

TempDir::TempDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::random_device rd;
  path_ = std::filesystem::temp_directory_path() /
          ("fj_stereo_" + std::string(info ? info->name() : "test") + "_" + std::to_string(rd()));
  std::filesystem::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

}  // namespace fj::test
