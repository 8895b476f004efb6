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

  fj::cli::CompareLabelsArgs compare;
  std::string compare_json;
  auto* cl = app.add_subcommand(
      "compare-labels",
      "Per-joint disagreement between two labels files (COCO keypoints, or the JSON of detect)");
  cl->add_option("a", compare.a, "Reference labels (COCO keypoints JSON)")->required();
  cl->add_option("b", compare.b, "Labels to compare: a second annotator's file or detect's JSON")
      ->required();
  cl->add_option("--json", compare_json, "Also write the comparison as JSON");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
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
