// fingerjoint-cli detect-stereo: 3D joints and scan targets from stereo pairs (core/stereo).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <ostream>
#include <string>

#include "commands.h"
#include "detector/atomic_file.h"
#include "detector/detector_options.h"
#include "detector/errors.h"
#include "detector/image_io.h"
#include "stereo/stereo_accuracy.h"
#include "stereo/stereo_detector.h"
#include "stereo/stereo_json.h"
#include "io/json_text.h"

namespace fj::cli {
namespace {

namespace fs = std::filesystem;
using core::Error;

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, v);
  return buf;
}

void printJoints(const core::StereoResult& r, std::ostream& out) {
  out << "  joint        table x/y/z mm              robot x/y/z mm            reproj L/R px  "
         "epipolar px  usable\n";
  for (const core::StereoJoint& j : r.joints) {
    std::string name = j.name();
    name.resize(12, ' ');
    out << "  " << name << " ";
    if (!j.triangulated) {
      out << "not triangulated";
      for (core::JointIssue i : j.issues) out << " " << core::toString(i);
      out << "\n";
      continue;
    }
    auto v3 = [](const Eigen::Vector3d& p) {
      std::string s = fixed(p.x(), 1) + " " + fixed(p.y(), 1) + " " + fixed(p.z(), 1);
      s.resize(27, ' ');
      return s;
    };
    out << v3(j.table_mm) << " " << v3(j.robot_mm) << " " << fixed(j.reprojection_left_px, 2) << "/"
        << fixed(j.reprojection_right_px, 2) << "      " << fixed(j.epipolar_px, 2) << "         "
        << (j.usable ? "yes" : "no");
    for (core::JointIssue i : j.issues) out << " " << core::toString(i);
    out << "\n";
  }
}

}  // namespace

int runDetectStereo(const DetectStereoArgs& args, std::ostream& out, std::ostream& err) {
  const char* me = "fingerjoint-cli detect-stereo: ";
  core::StereoTruth truth;
  std::vector<std::pair<fs::path, fs::path>> pairs;
  std::vector<const core::StereoTruthPair*> truth_of;
  fs::path calibration_file;
  std::optional<core::StereoDetector> stereo;
  try {
    if (args.truth) truth = core::loadStereoTruth(*args.truth);
    if (args.images.size() % 2 != 0)
      throw Error(core::ErrorCode::InvalidOptions, "images",
                  "give the images as pairs: LEFT RIGHT [LEFT RIGHT ...]");
    for (std::size_t i = 0; i + 1 < args.images.size(); i += 2)
      pairs.emplace_back(args.images[i], args.images[i + 1]);
    if (pairs.empty())
      for (const core::StereoTruthPair& p : truth.pairs) pairs.emplace_back(p.left, p.right);
    if (pairs.empty())
      throw Error(core::ErrorCode::InvalidOptions, "images",
                  "no stereo pairs given (LEFT RIGHT, or --truth with pairs)");
    for (const auto& [l, r] : pairs) {
      const core::StereoTruthPair* match = nullptr;
      for (const core::StereoTruthPair& p : truth.pairs)
        if (fs::weakly_canonical(p.left) == fs::weakly_canonical(l) &&
            fs::weakly_canonical(p.right) == fs::weakly_canonical(r))
          match = &p;
      truth_of.push_back(match);
    }
    calibration_file = args.calibration ? *args.calibration : truth.calibration;
    if (calibration_file.empty())
      throw Error(core::ErrorCode::InvalidOptions, "--calibration",
                  "a calibration file is needed (--calibration calib.yaml)");
    const core::StereoCalibration calibration = core::StereoCalibration::load(calibration_file);
    core::StereoOptions options;
    if (args.options_file) options.detector = core::DetectorOptions::load(*args.options_file);
    if (args.no_verify) options.detector.verification.enabled = false;
    options.rectify = !args.no_rectify;
    options.refine = !args.no_refine;
    stereo.emplace(calibration, options);
    fs::path bl = args.background_left ? *args.background_left : truth.background_left;
    fs::path br = args.background_right ? *args.background_right : truth.background_right;
    if (args.background_left.has_value() != args.background_right.has_value())
      throw Error(core::ErrorCode::InvalidOptions, "--background-left",
                  "give both --background-left and --background-right, or neither");
    if (!bl.empty() && !br.empty())
      stereo->setBackgrounds(core::loadImage(bl), core::loadImage(br));
  } catch (const Error& e) {
    err << me << e.what() << "\n";
    return 2;
  }

  nlohmann::ordered_json entries = nlohmann::ordered_json::array();
  std::vector<core::JointAccuracy> accuracy;
  int failed = 0, triangulated = 0, evaluated = 0;
  const bool print_joints = args.verbose || pairs.size() == 1;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const auto& [lp, rp] = pairs[i];
    core::StereoResult result;
    try {
      result = stereo->detect(core::loadImage(lp), core::loadImage(rp));
    } catch (const Error& e) {
      err << me << e.what() << "\n";
      nlohmann::ordered_json e_json;
      e_json["left"] = lp.string();
      e_json["right"] = rp.string();
      e_json["status"] = "error";
      e_json["message"] = e.what();
      entries.push_back(e_json);
      ++failed;
      continue;
    }
    const std::string error_message = result.left.error_message.empty()
                                          ? result.right.error_message
                                          : result.left.error_message;
    if (result.status == core::StereoStatus::Error) {
      err << me << lp.string() << ", " << rp.string() << ": " << error_message << "\n";
      ++failed;
    }
    if (result.status == core::StereoStatus::Triangulated) ++triangulated;
    nlohmann::ordered_json entry =
        core::stereoResultToJson(result, lp.string(), rp.string(),
                                 stereo->calibration().table_to_robot, stereo->options().targets);
    // A pair that could not be processed says why at the pair's level too, as an unreadable one
    // does.
    if (result.status == core::StereoStatus::Error) entry["message"] = error_message;
    if (truth_of[i]) {
      ++evaluated;
      const std::vector<core::JointAccuracy> acc = core::compareWithTruth(result, *truth_of[i]);
      for (const core::JointAccuracy& a : acc)
        for (auto& je : entry["joints"])
          if (je["name"] == a.name) {
            je["truth_error_mm"] = std::round(a.error_mm * 1000.0) / 1000.0;
            je["truth_error_2d_px"] = {{"left", std::round(a.left_2d_px * 100.0) / 100.0},
                                       {"right", std::round(a.right_2d_px * 100.0) / 100.0}};
          }
      accuracy.insert(accuracy.end(), acc.begin(), acc.end());
    }
    entries.push_back(entry);
    out << lp.string() << " + " << rp.string() << ": " << core::toString(result.status) << ", "
        << result.usableJointCount() << "/" << core::kStereoJointCount << " joints usable, "
        << result.usableTargetCount() << " targets, " << fixed(result.total_ms, 0) << " ms\n";
    if (print_joints && result.status == core::StereoStatus::Triangulated) printJoints(result, out);
  }
  try {
    core::writeFileAtomically(
        args.json_out,
        core::jsonText(core::stereoDocument(entries, calibration_file.string(),
                                            stereo->calibration()),
                       2) +
            "\n");
  } catch (const Error& e) {
    err << me << e.what() << "\n";
    return 2;
  }
  if (evaluated > 0) {
    const core::AccuracySummary s = core::summarise(accuracy, evaluated, triangulated);
    out << "accuracy against " << args.truth->string() << ": " << s.triangulated_pairs << "/"
        << s.pairs << " pairs triangulated, " << s.joints
        << " usable joints within half a finger width in 2D (" << s.excluded_2d
        << " beyond), 3D error median " << fixed(s.median_mm, 2) << " mm, 90% "
        << fixed(s.p90_mm, 2) << " mm, 99% " << fixed(s.p99_mm, 2) << " mm, max "
        << fixed(s.max_mm, 2) << " mm; within 1 mm " << fixed(100 * s.within_1mm, 1)
        << "%, within 3 mm " << fixed(100 * s.within_3mm, 1) << "%; median 2D error "
        << fixed(s.median_2d_px, 2) << " px\n";
  }
  return failed > 0 ? 1 : 0;
}

}  // namespace fj::cli
