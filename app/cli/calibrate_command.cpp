// fingerjoint-cli calibrate: intrinsic and stereo calibration from board pairs (core/stereo).
#include <cstdio>
#include <filesystem>
#include <ostream>
#include <string>

#include "commands.h"
#include "detector/atomic_file.h"
#include "detector/errors.h"
#include "folders.h"
#include "stereo/calibration_io.h"
#include "stereo/rectification.h"
#include "stereo/stereo_calibrator.h"

namespace fj::cli {
namespace {

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, v);
  return buf;
}

std::string padded(std::string s, std::size_t width) {
  if (s.size() < width) s.resize(width, ' ');
  return s;
}

}  // namespace

int runCalibrate(const CalibrateArgs& args, std::ostream& out, std::ostream& err) {
  const char* me = "fingerjoint-cli calibrate: ";
  core::CalibrationOptions options;
  std::vector<core::CalibrationPair> pairs;
  try {
    options.board = core::BoardSpec::parse(args.board);
    if (args.table_pair) options.table_pair = *args.table_pair;
    if (args.robot) options.table_to_robot = core::loadRigidTransform(*args.robot);
    options.check();
    pairs = core::findCalibrationPairs(args.pairs_dir);
  } catch (const core::Error& e) {
    err << me << e.what() << "\n";
    return 2;
  }
  out << "calibrating from " << pairs.size() << " pairs in " << args.pairs_dir.string()
      << " with a " << options.board.toString() << " board\n";

  core::CalibrationReport report;
  try {
    report = core::calibrateStereo(pairs, options);
  } catch (const core::Error& e) {
    err << me << e.what() << "\n";
    return 2;
  }
  out << "  pair              used   corners L/R   RMS L/R px     note\n";
  for (const core::PairReport& p : report.pairs) {
    out << "  " << padded(p.name, 18) << padded(p.used_stereo ? "yes" : "no", 7)
        << padded(std::to_string(p.corners_left) + "/" + std::to_string(p.corners_right), 14)
        << padded(p.used_left || p.used_right
                      ? fixed(p.rms_left_px, 3) + "/" + fixed(p.rms_right_px, 3)
                      : std::string("-"),
                  15)
        << (p.failure.empty() ? "" : p.failure + ": " + p.detail)
        << (p.defines_table ? (p.failure.empty() ? "table frame" : "; table frame") : "") << "\n";
  }
  const core::StereoCalibration& c = report.calibration;
  out << "used " << report.used_pairs << " of " << report.pairs.size()
      << " pairs; RMS reprojection error left " << fixed(report.rms_left_px, 3) << " px, right "
      << fixed(report.rms_right_px, 3) << " px, stereo " << fixed(report.rms_stereo_px, 3)
      << " px\n";
  out << "left  fx " << fixed(c.left.fx, 2) << " fy " << fixed(c.left.fy, 2) << " cx "
      << fixed(c.left.cx, 2) << " cy " << fixed(c.left.cy, 2) << " px\n";
  out << "right fx " << fixed(c.right.fx, 2) << " fy " << fixed(c.right.fy, 2) << " cx "
      << fixed(c.right.cx, 2) << " cy " << fixed(c.right.cy, 2) << " px\n";
  const core::StereoRectification rect = core::StereoRectification::compute(c);
  out << "baseline " << fixed(c.baselineMm(), 3) << " mm; rectified focal length "
      << fixed(rect.focalPx(), 2) << " px; table frame from pair '" << report.table_pair << "'\n";
  for (const std::string& w : report.warnings) err << me << "warning: " << w << "\n";

  try {
    // Every output's folder first: a calibration is not replaced by a run whose other outputs
    // cannot be written.
    makeFolder(args.out.parent_path());
    if (args.ros_dir) makeFolder(*args.ros_dir);
    if (args.report_json) makeFolder(args.report_json->parent_path());
    c.save(args.out);
    out << "wrote " << args.out.string() << "\n";
    if (args.ros_dir) {
      const auto [l, r] = core::saveRosCameraInfoPair(c, *args.ros_dir);
      out << "wrote " << l.string() << " and " << r.string() << "\n";
    }
    if (args.report_json) {
      core::writeFileAtomically(*args.report_json, core::calibrationReportJson(report));
      out << "wrote " << args.report_json->string() << "\n";
    }
  } catch (const core::Error& e) {
    err << me << e.what() << "\n";
    return 2;
  }
  return 0;
}

}  // namespace fj::cli
