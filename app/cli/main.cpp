// fingerjoint-cli: parses the command line and hands over to the command implementations.
#include <CLI/CLI.hpp>
#include <iostream>

#include "commands.h"

int main(int argc, char** argv) {
  CLI::App app{"FingerJoint: finger joint detection for autonomous ultrasound scans",
               "fingerjoint-cli"};
  app.set_version_flag("--version", std::string("fingerjoint-cli ") + FJ_VERSION);
  app.require_subcommand(1);

  fj::cli::DetectArgs detect;
  std::string background, options_file, overlay;
  auto* d = app.add_subcommand(
      "detect", "Detect the hand, fingertips, gaps and joints in images and write JSON");
  d->add_option("images", detect.images, "Image files (PNG, JPEG, ...)")->required();
  d->add_option("--background", background,
                "Empty-table frame of the same size (else estimated per image)");
  d->add_option("--options", options_file, "Detector options (YAML)");
  d->add_flag("--no-verify", detect.no_verify, "Report joints whatever verification would say");
  d->add_flag("--palm-up", detect.palm_up, "The palm faces the camera (flips left and right)");
  d->add_option("--json", detect.json_out, "Output JSON file")->required();
  d->add_option("--overlay", overlay, "Folder for one overlay image per input");

  fj::cli::EvalArgs eval;
  std::string images_dir, eval_background, eval_options, boxes, subjects, backgrounds;
  auto* e = app.add_subcommand(
      "eval", "Evaluate the detector against labelled images (COCO keypoints) and write a report");
  e->add_option("--labels", eval.labels, "COCO keypoints JSON with the 21-point hand layout")
      ->required();
  e->add_option("--images", images_dir,
                "Folder of the images (default: <labels folder>/images, else the labels folder)");
  e->add_option(
      "--background", eval_background,
      "Empty-table frame for all images (else each image's background field, else estimated)");
  e->add_option("--options", eval_options, "Detector options (YAML)");
  e->add_flag("--no-verify", eval.no_verify, "Switch verification off");
  e->add_option(
      "--boxes", boxes,
      "boxes.json with person-drawn fingertip boxes: share of tips inside, for all its images");
  e->add_option("--subjects", subjects,
                "HandInfo.csv (columns id, imageName): subject of each image");
  e->add_option("--backgrounds", backgrounds, "Folder of per-subject empty-table frames <id>.png");
  e->add_flag("--sequence", eval.sequence,
              "The images are one sequence of a still hand (file-name order): report jitter");
  e->add_flag("--no-plots", eval.no_plots, "Do not draw the PNG plots");
  e->add_option("--worst", eval.worst, "How many worst frames get an overlay (default 10)");
  e->add_option("--split-by", eval.split_by,
                "Also split the results by this per-image field of the labels (repeatable; e.g. "
                "mcp_annotators; arrays are joined with +)");
  e->add_option("--report", eval.report_dir,
                "Output folder for report.json, per_joint.csv, report.md and plots")
      ->required();

  fj::cli::SynthArgs synth;
  std::string synth_out;
  auto* s = app.add_subcommand("synth", "Write synthetic hand images with exact ground truth");
  s->add_option("--count", synth.count, "Number of images (stereo: pairs), >= 1");
  s->add_option("--seed", synth.seed, "Random seed (same seed, same files)");
  s->add_option("--size", synth.size, "Image size WxH, each side 64..8192 (default 1024x768)");
  s->add_option("--table", synth.table, "dark, light or mixed (default mixed)");
  s->add_flag("--stereo", synth.stereo,
              "Stereo pairs, calibration and boards instead of single images");
  s->add_flag("--sequence", synth.sequence,
              "One still hand over all frames (tremor and noise only)");
  s->add_option("--motion-blur", synth.motion_blur, "Probability of a motion-blurred frame (0..1)");
  s->add_option("--noise", synth.noise, "Sensor noise sigma in grey levels (default 2)");
  s->add_option("--touching", synth.touching, "Probability that two neighbouring fingers touch");
  s->add_option("--partial", synth.partial, "Probability of a hand partly outside the view");
  s->add_option("--boards", synth.boards, "Stereo: number of chessboard pairs (default 12)");
  s->add_flag("--charuco", synth.charuco, "Stereo: also ChArUco board pairs");
  s->add_option("--out", synth_out, "Output folder (default ./synth; must be new or empty)");
  s->add_flag("--overwrite", synth.overwrite,
              "Write into an output folder that is not empty (same-named files are replaced)");

  fj::cli::CalibrateArgs calibrate;
  std::string cal_ros, cal_table, cal_robot, cal_report;
  auto* cal = app.add_subcommand(
      "calibrate", "Calibrate the stereo camera from image pairs of a chessboard or ChArUco board");
  cal->add_option("--pairs", calibrate.pairs_dir,
                  "Folder of board pairs: left/NAME + right/NAME, or left_NAME + right_NAME files")
      ->required();
  cal->add_option("--board", calibrate.board,
                  "chessboard:COLSxROWS:SQUAREmm (inner corners) or "
                  "charuco:COLSxROWS:SQUAREmm:MARKERmm[:DICT] (squares)")
      ->required();
  cal->add_option("--out", calibrate.out, "Output calibration YAML")->required();
  cal->add_option("--ros", cal_ros,
                  "Also write ROS camera_info files left.yaml and right.yaml here");
  cal->add_option("--table-pair", cal_table,
                  "The pair whose board lies flat on the table (default: a pair named *table*)");
  cal->add_option("--robot", cal_robot,
                  "table_to_robot 4x4 transform file (hand-eye calibration; default identity)");
  cal->add_option("--report", cal_report, "Write the per-pair report as JSON");

  fj::cli::ImportRosArgs import_ros;
  std::string ir_robot;
  auto* ir = app.add_subcommand(
      "import-ros",
      "Make a stereo calibration YAML from the ROS camera_info files of a rectified pair");
  ir->add_option("--left", import_ros.left, "camera_info YAML of the left camera")->required();
  ir->add_option("--right", import_ros.right, "camera_info YAML of the right camera")->required();
  ir->add_option("--table", import_ros.table,
                 "table_to_left 4x4 transform file, mm (camera_info has no table frame)")
      ->required();
  ir->add_option("--robot", ir_robot,
                 "table_to_robot 4x4 transform file (hand-eye calibration; default identity)");
  ir->add_option("--out", import_ros.out, "Output calibration YAML")->required();

  fj::cli::DetectStereoArgs stereo;
  std::string st_calibration, st_bg_left, st_bg_right, st_options, st_truth;
  auto* ds = app.add_subcommand(
      "detect-stereo",
      "Detect the joints in stereo pairs, triangulate them and compute the robot's scan targets");
  ds->add_option("images", stereo.images,
                 "LEFT RIGHT [LEFT RIGHT ...] raw camera images (default: the pairs of --truth)");
  ds->add_option("--calibration", st_calibration,
                 "Stereo calibration YAML (fingerjoint-cli calibrate; default: that of --truth)");
  ds->add_option("--background-left", st_bg_left, "Empty-table frame of the left camera");
  ds->add_option("--background-right", st_bg_right, "Empty-table frame of the right camera");
  ds->add_option("--options", st_options, "Detector options (YAML)");
  ds->add_option("--truth", st_truth,
                 "truth.json of a synthetic stereo set (fingerjoint-cli synth --stereo): "
                 "print the 3D accuracy");
  ds->add_flag("--no-verify", stereo.no_verify, "Switch the detector's verification off");
  ds->add_flag("--no-rectify", stereo.no_rectify, "Detect in the raw images instead of rectified");
  ds->add_flag("--no-refine", stereo.no_refine,
               "Triangulate the detections as they are (no centre-line refinement)");
  ds->add_flag("--verbose", stereo.verbose, "Print the joints of every pair");
  ds->add_option("--json", stereo.json_out, "Output JSON file")->required();

  fj::cli::CompareLabelsArgs compare;
  std::string compare_json;
  auto* cl = app.add_subcommand(
      "compare-labels",
      "Per-joint disagreement between two labels files (COCO keypoints, or the JSON of detect)");
  cl->add_option("a", compare.a, "Reference labels (COCO keypoints JSON)")->required();
  cl->add_option("b", compare.b, "Labels to compare: a second annotator's file or detect's JSON")
      ->required();
  cl->add_option("--json", compare_json, "Also write the comparison as JSON");

  // A first word that names no command would otherwise get "A subcommand is required".
  if (argc > 1 && argv[1][0] != '-') {
    std::string known;
    bool found = false;
    for (const CLI::App* sub : app.get_subcommands({})) {
      found = found || sub->get_name() == argv[1];
      known += (known.empty() ? "" : ", ") + sub->get_name();
    }
    if (!found) {
      std::cerr << "fingerjoint-cli: unknown command '" << argv[1] << "' (commands: " << known
                << "; --help lists them)\n";
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& err) {
    const int code = app.exit(err);
    return code == 0 ? 0 : 2;  // --help and --version succeed; bad arguments are exit code 2
  }
  if (cal->parsed()) {
    if (!cal_ros.empty()) calibrate.ros_dir = cal_ros;
    if (!cal_table.empty()) calibrate.table_pair = cal_table;
    if (!cal_robot.empty()) calibrate.robot = cal_robot;
    if (!cal_report.empty()) calibrate.report_json = cal_report;
    return fj::cli::runCalibrate(calibrate, std::cout, std::cerr);
  }
  if (ir->parsed()) {
    if (!ir_robot.empty()) import_ros.robot = ir_robot;
    return fj::cli::runImportRos(import_ros, std::cout, std::cerr);
  }
  if (ds->parsed()) {
    auto opt = [](const std::string& v) {
      return v.empty() ? std::nullopt : std::optional<std::filesystem::path>(v);
    };
    stereo.calibration = opt(st_calibration);
    stereo.background_left = opt(st_bg_left);
    stereo.background_right = opt(st_bg_right);
    stereo.options_file = opt(st_options);
    stereo.truth = opt(st_truth);
    return fj::cli::runDetectStereo(stereo, std::cout, std::cerr);
  }
  if (s->parsed()) {
    if (!synth_out.empty()) synth.out = synth_out;
    return fj::cli::runSynth(synth, std::cout, std::cerr);
  }
  if (e->parsed()) {
    auto opt = [](const std::string& text) {
      return text.empty() ? std::nullopt : std::optional<std::filesystem::path>(text);
    };
    eval.images_dir = opt(images_dir);
    eval.background = opt(eval_background);
    eval.options_file = opt(eval_options);
    eval.boxes = opt(boxes);
    eval.subjects = opt(subjects);
    eval.backgrounds_dir = opt(backgrounds);
    return fj::cli::runEval(eval, std::cout, std::cerr);
  }
  if (d->parsed()) {
    if (!background.empty()) detect.background = background;
    if (!options_file.empty()) detect.options_file = options_file;
    if (!overlay.empty()) detect.overlay_dir = overlay;
    return fj::cli::runDetect(detect, std::cerr);
  }
  if (cl->parsed()) {
    if (!compare_json.empty()) compare.json_out = compare_json;
    return fj::cli::runCompareLabels(compare, std::cout, std::cerr);
  }
  return 2;
}
