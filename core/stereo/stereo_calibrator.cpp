#include "stereo/stereo_calibrator.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/calib3d.hpp>
#include <set>

#include "detector/errors.h"
#include "detector/image_io.h"
#include "io/json_text.h"

namespace fj::core {
namespace {

namespace fs = std::filesystem;

struct Loaded {
  cv::Mat left, right;
  std::string failure, detail;
};
using Loader = std::function<Loaded(std::size_t)>;

bool isImage(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".bmp" || ext == ".tif" ||
         ext == ".tiff";
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, v);
  return buf;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// RMS distance between the projections of `object` at (rvec, tvec) and `image`, px.
double viewRms(const std::vector<cv::Point3f>& object, const std::vector<cv::Point2f>& image,
               const cv::Mat& K, const cv::Mat& D, const cv::Mat& rvec, const cv::Mat& tvec) {
  std::vector<cv::Point2f> projected;
  cv::projectPoints(object, rvec, tvec, K, D, projected);
  double sum = 0.0;
  for (std::size_t i = 0; i < image.size(); ++i) {
    const cv::Point2f d = projected[i] - image[i];
    sum += d.x * d.x + d.y * d.y;
  }
  return std::sqrt(sum / static_cast<double>(std::max<std::size_t>(1, image.size())));
}

struct CameraFit {
  cv::Mat K, D;
  double rms = 0.0;
};

// Calibrates one camera from views[i] (those with `use[i]`), dropping outlier views once.
CameraFit calibrateCamera(const std::vector<BoardDetection>& views, std::vector<bool>& use,
                          cv::Size size, const CalibrationOptions& o, std::vector<double>& view_rms,
                          std::vector<bool>& outlier) {
  CameraFit fit;
  const int flags = o.fix_k3 ? cv::CALIB_FIX_K3 : 0;
  for (int round = 0; round < 2; ++round) {
    std::vector<std::vector<cv::Point3f>> obj;
    std::vector<std::vector<cv::Point2f>> img;
    std::vector<std::size_t> index;
    for (std::size_t i = 0; i < views.size(); ++i)
      if (use[i]) {
        obj.push_back(views[i].object_points);
        img.push_back(views[i].image_points);
        index.push_back(i);
      }
    if (obj.size() < 3) return fit;
    std::vector<cv::Mat> rvecs, tvecs;
    fit.K = cv::Mat();
    fit.D = cv::Mat::zeros(1, 5, CV_64F);
    fit.rms = cv::calibrateCamera(
        obj, img, size, fit.K, fit.D, rvecs, tvecs, flags,
        cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-9));
    std::vector<double> rms;
    for (std::size_t k = 0; k < index.size(); ++k) {
      view_rms[index[k]] = viewRms(obj[k], img[k], fit.K, fit.D, rvecs[k], tvecs[k]);
      rms.push_back(view_rms[index[k]]);
    }
    if (round == 1) break;
    const double limit = std::max(o.max_view_rms_px, 3.0 * median(rms));
    bool dropped = false;
    for (std::size_t k = 0; k < index.size(); ++k)
      if (view_rms[index[k]] > limit && index.size() > 3) {
        use[index[k]] = false;
        outlier[index[k]] = true;
        dropped = true;
      }
    if (!dropped) break;
  }
  return fit;
}

// Common corners of two detections (by id), in the left detection's order.
void commonCorners(const BoardDetection& l, const BoardDetection& r, std::vector<cv::Point3f>& obj,
                   std::vector<cv::Point2f>& pl, std::vector<cv::Point2f>& pr) {
  std::map<int, std::size_t> right_index;
  for (std::size_t i = 0; i < r.ids.size(); ++i) right_index[r.ids[i]] = i;
  for (std::size_t i = 0; i < l.ids.size(); ++i) {
    const auto it = right_index.find(l.ids[i]);
    if (it == right_index.end()) continue;
    obj.push_back(l.object_points[i]);
    pl.push_back(l.image_points[i]);
    pr.push_back(r.image_points[it->second]);
  }
}

Eigen::Matrix4d boardTableFrame(const BoardDetection& view, const cv::Mat& K, const cv::Mat& D) {
  cv::Mat rvec, tvec;
  cv::solvePnP(view.object_points, view.image_points, K, D, rvec, tvec, false,
               cv::SOLVEPNP_ITERATIVE);
  cv::Mat Rm;
  cv::Rodrigues(rvec, Rm);
  Eigen::Matrix3d Rb;
  Eigen::Vector3d tb;
  for (int r = 0; r < 3; ++r) {
    tb(r) = tvec.at<double>(r);
    for (int c = 0; c < 3; ++c) Rb(r, c) = Rm.at<double>(r, c);
  }
  // Table axes in camera coordinates: x along the board's first row, z the board normal pointing
  // towards the camera (the camera centre, the origin, must lie on the positive side), y = z x x.
  const Eigen::Vector3d x = Rb.col(0).normalized();
  Eigen::Vector3d z = Rb.col(2).normalized();
  if (z.dot(-tb) < 0.0) z = -z;
  const Eigen::Vector3d y = z.cross(x).normalized();
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.block<3, 1>(0, 0) = x;
  T.block<3, 1>(0, 1) = y;
  T.block<3, 1>(0, 2) = z;
  T.block<3, 1>(0, 3) = tb;
  return T;
}

CalibrationReport run(const std::vector<std::string>& names, const std::vector<fs::path>& lefts,
                      const std::vector<fs::path>& rights, const Loader& load,
                      const CalibrationOptions& options, const CalibrationProgress& progress) {
  options.check();
  const std::size_t n = names.size();
  const std::string subject =
      !lefts.empty() && !lefts[0].empty() ? lefts[0].parent_path().string() : "calibration";
  CalibrationReport report;
  report.pairs.resize(n);
  std::vector<BoardDetection> dl(n), dr(n);
  cv::Size size;
  const int total = static_cast<int>(n) + 2;
  auto step = [&](int done, const std::string& what) {
    if (progress && !progress(done, total, what)) throw CalibrationCancelled();
  };

  for (std::size_t i = 0; i < n; ++i) {
    PairReport& p = report.pairs[i];
    p.name = names[i];
    p.left = lefts[i];
    p.right = rights[i];
    step(static_cast<int>(i), "detecting the board in pair " + p.name);
    Loaded img = load(i);
    if (!img.failure.empty()) {
      p.failure = img.failure;
      p.detail = img.detail;
      continue;
    }
    if (size.empty()) size = img.left.size();
    if (img.left.size() != size || img.right.size() != size) {
      p.failure = "size_mismatch";
      p.detail = "image size " + std::to_string(img.left.cols) + "x" +
                 std::to_string(img.left.rows) + " / " + std::to_string(img.right.cols) + "x" +
                 std::to_string(img.right.rows) + " differs from the first pair's " +
                 std::to_string(size.width) + "x" + std::to_string(size.height);
      continue;
    }
    dl[i] = detectBoard(img.left, options.board, options.min_charuco_corners);
    dr[i] = detectBoard(img.right, options.board, options.min_charuco_corners);
    p.board_left = dl[i].found;
    p.board_right = dr[i].found;
    p.corners_left = static_cast<int>(dl[i].image_points.size());
    p.corners_right = static_cast<int>(dr[i].image_points.size());
    if (dl[i].failure == "charuco_unsupported") {
      p.failure = "charuco_unsupported";
      p.detail = "this build has no ChArUco support (OpenCV's aruco module was not found)";
    } else if (!p.board_left && !p.board_right) {
      p.failure = "board_not_found_both";
      p.detail = "the board (" + options.board.toString() + ") was not found in either image";
    } else if (!p.board_left) {
      p.failure = "board_not_found_left";
      p.detail = "the board was not found in the left image (" + dl[i].failure + ")";
    } else if (!p.board_right) {
      p.failure = "board_not_found_right";
      p.detail = "the board was not found in the right image (" + dr[i].failure + ")";
    }
  }

  // Intrinsics per camera.
  step(static_cast<int>(n), "calibrating each camera");
  std::vector<bool> use_l(n), use_r(n), out_l(n, false), out_r(n, false);
  for (std::size_t i = 0; i < n; ++i) {
    use_l[i] = dl[i].found;
    use_r[i] = dr[i].found;
  }
  std::vector<double> rms_l(n, 0.0), rms_r(n, 0.0);
  CameraFit fl = calibrateCamera(dl, use_l, size, options, rms_l, out_l);
  CameraFit fr = calibrateCamera(dr, use_r, size, options, rms_r, out_r);

  // Stereo pairs.
  std::vector<std::vector<cv::Point3f>> obj;
  std::vector<std::vector<cv::Point2f>> img_l, img_r;
  std::vector<std::size_t> index;
  for (std::size_t i = 0; i < n; ++i) {
    PairReport& p = report.pairs[i];
    p.used_left = use_l[i] && !fl.K.empty();
    p.used_right = use_r[i] && !fr.K.empty();
    if (out_l[i] || out_r[i]) {
      p.failure = "reprojection_outlier";
      p.detail = "reprojection RMS " + fixed(out_l[i] ? rms_l[i] : rms_r[i], 2) + " px in the " +
                 (out_l[i] ? "left" : "right") +
                 " image is far above the other views' (blurred or misdetected board)";
    }
    if (!p.failure.empty() || !p.used_left || !p.used_right) continue;
    std::vector<cv::Point3f> o;
    std::vector<cv::Point2f> a, b;
    commonCorners(dl[i], dr[i], o, a, b);
    p.common_corners = static_cast<int>(o.size());
    const int needed = options.board.type == BoardType::Chessboard
                           ? options.board.cornerCount()
                           : std::max(6, options.min_charuco_corners);
    if (p.common_corners < needed) {
      p.failure = "too_few_common_corners";
      p.detail = std::to_string(p.common_corners) + " corners seen in both images, " +
                 std::to_string(needed) + " needed";
      continue;
    }
    obj.push_back(std::move(o));
    img_l.push_back(std::move(a));
    img_r.push_back(std::move(b));
    index.push_back(i);
  }
  if (static_cast<int>(index.size()) < options.min_pairs || fl.K.empty() || fr.K.empty()) {
    std::map<std::string, int> why;
    for (const PairReport& p : report.pairs)
      if (!p.failure.empty()) ++why[p.failure];
    std::string summary;
    for (const auto& [code, count] : why)
      summary += (summary.empty() ? "" : ", ") + std::to_string(count) + " " + code;
    std::size_t both = 0;
    for (std::size_t i = 0; i < n; ++i) both += dl[i].found && dr[i].found ? 1 : 0;
    // Each camera's intrinsics need at least 3 views of the board, whatever min_pairs says.
    const std::string usable = index.size() < both && !fl.K.empty() && !fr.K.empty()
                                   ? ", " + std::to_string(index.size()) + " of them usable"
                                   : "";
    throw Error(ErrorCode::InvalidCalibration, subject,
                "only " + std::to_string(both) + " of " + std::to_string(n) +
                    " pairs show the board (" + options.board.toString() + ") in both images" +
                    usable + "; at least " + std::to_string(std::max(options.min_pairs, 3)) +
                    " are needed" + (summary.empty() ? "" : " (rejected: " + summary + ")"));
  }

  step(static_cast<int>(n) + 1, "calibrating the stereo pair");
  cv::Mat K1 = fl.K.clone(), D1 = fl.D.clone(), K2 = fr.K.clone(), D2 = fr.D.clone();
  cv::Mat R, T, E, F, per_view;
  int flags = cv::CALIB_USE_INTRINSIC_GUESS;
  if (options.fix_k3) flags |= cv::CALIB_FIX_K3;
  const cv::TermCriteria criteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 200, 1e-10);
  double rms_stereo = cv::stereoCalibrate(obj, img_l, img_r, K1, D1, K2, D2, size, R, T, E, F,
                                          per_view, flags, criteria);
  // Drop stereo outliers once (a pair whose two views disagree, e.g. the board moved between the
  // two exposures).
  {
    std::vector<double> pv;
    for (int k = 0; k < per_view.rows; ++k)
      pv.push_back(std::max(per_view.at<double>(k, 0), per_view.at<double>(k, 1)));
    const double limit = std::max(options.max_view_rms_px, 3.0 * median(pv));
    std::vector<std::size_t> keep;
    for (std::size_t k = 0; k < index.size(); ++k)
      if (pv[k] <= limit) keep.push_back(k);
    if (keep.size() < index.size() && static_cast<int>(keep.size()) >= options.min_pairs) {
      std::vector<std::vector<cv::Point3f>> o2;
      std::vector<std::vector<cv::Point2f>> a2, b2;
      std::vector<std::size_t> i2;
      for (std::size_t k = 0; k < index.size(); ++k) {
        if (std::find(keep.begin(), keep.end(), k) != keep.end()) {
          o2.push_back(obj[k]);
          a2.push_back(img_l[k]);
          b2.push_back(img_r[k]);
          i2.push_back(index[k]);
        } else {
          PairReport& p = report.pairs[index[k]];
          p.failure = "reprojection_outlier";
          p.detail = "stereo reprojection RMS " + fixed(pv[k], 2) +
                     " px is far above the other pairs' (did the board move between the two "
                     "exposures?)";
        }
      }
      obj = std::move(o2);
      img_l = std::move(a2);
      img_r = std::move(b2);
      index = std::move(i2);
      K1 = fl.K.clone();
      D1 = fl.D.clone();
      K2 = fr.K.clone();
      D2 = fr.D.clone();
      rms_stereo = cv::stereoCalibrate(obj, img_l, img_r, K1, D1, K2, D2, size, R, T, E, F,
                                       per_view, flags, criteria);
    }
  }
  if (!std::isfinite(rms_stereo) || cv::norm(T) <= 0.0)
    throw Error(ErrorCode::InvalidCalibration, subject, "the stereo calibration did not converge");

  // Per-camera RMS with the final intrinsics (board pose fitted per view).
  auto cameraRms = [&](const std::vector<BoardDetection>& views, const std::vector<bool>& use,
                       const cv::Mat& K, const cv::Mat& D, std::vector<double>& per) {
    double sum = 0.0;
    std::size_t count = 0;
    for (std::size_t i = 0; i < views.size(); ++i) {
      if (!use[i]) continue;
      cv::Mat rvec, tvec;
      cv::solvePnP(views[i].object_points, views[i].image_points, K, D, rvec, tvec);
      per[i] = viewRms(views[i].object_points, views[i].image_points, K, D, rvec, tvec);
      sum += per[i] * per[i] * static_cast<double>(views[i].image_points.size());
      count += views[i].image_points.size();
    }
    return count ? std::sqrt(sum / static_cast<double>(count)) : 0.0;
  };
  report.rms_left_px = cameraRms(dl, use_l, K1, D1, rms_l);
  report.rms_right_px = cameraRms(dr, use_r, K2, D2, rms_r);
  report.rms_stereo_px = rms_stereo;
  for (std::size_t i = 0; i < n; ++i) {
    PairReport& p = report.pairs[i];
    p.rms_left_px = p.used_left ? rms_l[i] : 0.0;
    p.rms_right_px = p.used_right ? rms_r[i] : 0.0;
  }
  for (std::size_t i : index) report.pairs[i].used_stereo = true;
  report.used_pairs = static_cast<int>(index.size());

  // The table frame.
  std::optional<std::size_t> table;
  if (options.table_pair) {
    for (std::size_t i = 0; i < n; ++i)
      if (names[i] == *options.table_pair) table = i;
    if (!table)
      throw Error(
          ErrorCode::InvalidOptions, "table_pair",
          "no pair named '" + *options.table_pair + "' among the " + std::to_string(n) + " pairs");
    if (!dl[*table].found)
      throw Error(ErrorCode::InvalidCalibration, lefts[*table].string(),
                  "the table pair's left image does not show the board");
    report.table_from_flat_board = true;
  } else {
    for (std::size_t i = 0; i < n && !table; ++i)
      if (lower(names[i]).find("table") != std::string::npos && dl[i].found) table = i;
    report.table_from_flat_board = table.has_value();
    if (!table) {
      table = index.front();
      report.warnings.push_back(
          "no pair shows the board lying on the table (name one with --table-pair, or call it "
          "'table'): the table frame is the board of pair '" +
          names[*table] +
          "', which is probably tilted; 3D positions in the table and robot "
          "frames will be wrong");
    }
  }
  report.table_pair = names[*table];
  report.pairs[*table].defines_table = true;

  auto toEigen3 = [](const cv::Mat& m) {
    Eigen::Matrix3d e;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) e(r, c) = m.at<double>(r, c);
    return e;
  };
  auto camera = [&](const cv::Mat& K, const cv::Mat& D) {
    PinholeCamera c;
    c.image_size = size;
    c.fx = K.at<double>(0, 0);
    c.fy = K.at<double>(1, 1);
    c.cx = K.at<double>(0, 2);
    c.cy = K.at<double>(1, 2);
    const cv::Mat d = D.reshape(1, 1);
    auto coeff = [&](int k) { return k < d.cols ? d.at<double>(0, k) : 0.0; };
    c.distortion = {coeff(0), coeff(1), coeff(2), coeff(3), coeff(4)};
    return c;
  };
  StereoCalibration& c = report.calibration;
  c.left = camera(K1, D1);
  c.right = camera(K2, D2);
  c.R = toEigen3(R);
  // stereoCalibrate's R is orthonormal to ~1e-12; clean it so the file passes the 1e-6 check
  // whatever the rounding.
  {
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(c.R, Eigen::ComputeFullU | Eigen::ComputeFullV);
    c.R = svd.matrixU() * svd.matrixV().transpose();
  }
  c.T = Eigen::Vector3d(T.at<double>(0), T.at<double>(1), T.at<double>(2));
  c.table_to_left = boardTableFrame(dl[*table], K1, D1);
  c.table_to_robot = options.table_to_robot;
  c.rms_left_px = report.rms_left_px;
  c.rms_right_px = report.rms_right_px;
  c.rms_stereo_px = report.rms_stereo_px;
  c.updateCameraPoses();
  c.check(subject);
  return report;
}

}  // namespace

void CalibrationOptions::check() const {
  board.check();
  if (min_pairs < 1 || min_pairs > 1000)
    throw Error(ErrorCode::InvalidOptions, "calibration.min_pairs", "must be in [1, 1000]");
  if (!(max_view_rms_px > 0.0 && max_view_rms_px < 100.0))
    throw Error(ErrorCode::InvalidOptions, "calibration.max_view_rms_px", "must be in (0, 100) px");
  if (min_charuco_corners < 4 || min_charuco_corners > 10000)
    throw Error(ErrorCode::InvalidOptions, "calibration.min_charuco_corners", "must be at least 4");
  checkRigidTransform(table_to_robot, "calibration options", "table_to_robot");
}

std::vector<CalibrationPair> findCalibrationPairs(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw Error(ErrorCode::FileNotFound, dir.string(), "is not a folder");
  std::vector<CalibrationPair> pairs;
  if (fs::is_directory(dir / "left", ec) && fs::is_directory(dir / "right", ec)) {
    for (const auto& e : fs::directory_iterator(dir / "left", ec)) {
      if (!e.is_regular_file() || !isImage(e.path())) continue;
      CalibrationPair p;
      p.name = e.path().stem().string();
      p.left = e.path();
      const fs::path r = dir / "right" / e.path().filename();
      if (fs::exists(r, ec)) p.right = r;
      pairs.push_back(p);
    }
  } else {
    for (const auto& e : fs::directory_iterator(dir, ec)) {
      if (!e.is_regular_file() || !isImage(e.path())) continue;
      const std::string file = e.path().filename().string();
      const std::string lf = lower(file);
      const std::size_t at = lf.find("left");
      if (at == std::string::npos) continue;
      const std::string partner_lower = lf.substr(0, at) + "right" + lf.substr(at + 4);
      CalibrationPair p;
      p.left = e.path();
      // Keep the user's capitalisation for the name: the stem with "left" removed.
      std::string stem = e.path().stem().string();
      const std::size_t sat = lower(stem).find("left");
      const std::string joined = stem.substr(0, sat) + "_" + stem.substr(sat + 4);
      std::string name;
      for (char ch : joined) {
        const bool sep = ch == '_' || ch == '-' || ch == ' ' || ch == '.';
        if (sep && (name.empty() || name.back() == '_')) continue;
        name += sep ? '_' : ch;
      }
      while (!name.empty() && name.back() == '_') name.pop_back();
      p.name = name.empty() ? stem : name;
      for (const auto& f : fs::directory_iterator(dir, ec))
        if (f.is_regular_file() && lower(f.path().filename().string()) == partner_lower)
          p.right = f.path();
      pairs.push_back(p);
    }
  }
  if (pairs.empty())
    throw Error(ErrorCode::FileNotFound, dir.string(),
                "holds no left images (expected left/NAME + right/NAME, or files named like "
                "left_01.png + right_01.png)");
  std::sort(pairs.begin(), pairs.end(), [](const CalibrationPair& a, const CalibrationPair& b) {
    return a.left.filename() < b.left.filename();
  });
  return pairs;
}

CalibrationReport calibrateStereo(const std::vector<CalibrationPair>& pairs,
                                  const CalibrationOptions& options,
                                  const CalibrationProgress& progress) {
  std::vector<std::string> names;
  std::vector<fs::path> lefts, rights;
  for (const CalibrationPair& p : pairs) {
    names.push_back(p.name);
    lefts.push_back(p.left);
    rights.push_back(p.right);
  }
  const Loader load = [&](std::size_t i) {
    Loaded l;
    try {
      l.left = loadImage(pairs[i].left);
    } catch (const Error& e) {
      l.failure = "left_unreadable";
      l.detail = e.what();
      return l;
    }
    if (pairs[i].right.empty()) {
      l.failure = "right_missing";
      l.detail = "no right image belongs to " + pairs[i].left.filename().string();
      return l;
    }
    try {
      l.right = loadImage(pairs[i].right);
    } catch (const Error& e) {
      l.failure = "right_unreadable";
      l.detail = e.what();
    }
    return l;
  };
  return run(names, lefts, rights, load, options, progress);
}

CalibrationReport calibrateStereoImages(const std::vector<CalibrationImages>& pairs,
                                        const CalibrationOptions& options,
                                        const CalibrationProgress& progress) {
  std::vector<std::string> names;
  for (const CalibrationImages& p : pairs) names.push_back(p.name);
  const std::vector<fs::path> none(pairs.size());
  const Loader load = [&](std::size_t i) {
    Loaded l;
    try {
      l.left = toBgr8(pairs[i].left, pairs[i].name + " (left)");
    } catch (const Error& e) {
      l.failure = "left_unreadable";
      l.detail = e.what();
      return l;
    }
    try {
      l.right = toBgr8(pairs[i].right, pairs[i].name + " (right)");
    } catch (const Error& e) {
      l.failure = "right_unreadable";
      l.detail = e.what();
    }
    return l;
  };
  return run(names, none, none, load, options, progress);
}

std::string calibrationReportJson(const CalibrationReport& report) {
  nlohmann::ordered_json j;
  j["format"] = "fingerjoint_calibration_report";
  j["version"] = 1;
  j["used_pairs"] = report.used_pairs;
  j["rms_px"] = {{"left", report.rms_left_px},
                 {"right", report.rms_right_px},
                 {"stereo", report.rms_stereo_px}};
  j["baseline_mm"] = report.calibration.baselineMm();
  j["table_pair"] = report.table_pair;
  j["table_from_flat_board"] = report.table_from_flat_board;
  j["warnings"] = report.warnings;
  nlohmann::ordered_json pairs = nlohmann::ordered_json::array();
  for (const PairReport& p : report.pairs) {
    nlohmann::ordered_json e;
    e["name"] = p.name;
    e["left"] = p.left.string();
    e["right"] = p.right.string();
    e["used"] = p.used_stereo;
    e["failure"] =
        p.failure.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(p.failure);
    e["detail"] = p.detail;
    e["board_found"] = {{"left", p.board_left}, {"right", p.board_right}};
    e["corners"] = {
        {"left", p.corners_left}, {"right", p.corners_right}, {"common", p.common_corners}};
    e["rms_px"] = {{"left", p.rms_left_px}, {"right", p.rms_right_px}};
    e["defines_table"] = p.defines_table;
    pairs.push_back(e);
  }
  j["pairs"] = pairs;
  return jsonText(j, 2) + "\n";
}

}  // namespace fj::core
