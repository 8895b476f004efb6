#include <filesystem>
#include <set>
#include <ostream>

#include "commands.h"
#include "detector/atomic_file.h"
#include "detector/detector.h"
#include "detector/errors.h"
#include "detector/image_io.h"
#include "detector/overlay.h"
#include "io/json_text.h"
#include "io/result_json.h"
#include "progress.h"

namespace fj::cli {

namespace fs = std::filesystem;
using fj::core::Error;

int runDetect(const DetectArgs& args, std::ostream& err) {
  core::DetectorOptions options;
  core::Detector detector;
  try {
    if (args.options_file) options = core::DetectorOptions::load(*args.options_file);
    if (args.no_verify) options.verification.enabled = false;
    if (args.palm_up) options.hand_frame.palm_faces_camera = true;
    detector.setOptions(options);
    if (args.background) detector.setBackground(core::loadImage(*args.background));
    if (args.overlay_dir) {
      std::error_code ec;
      fs::create_directories(*args.overlay_dir, ec);
      if (ec)
        throw Error(core::ErrorCode::WriteFailed, args.overlay_dir->string(),
                    "cannot create folder: " + ec.message());
    }
  } catch (const Error& e) {
    err << "fingerjoint-cli detect: " << e.what() << "\n";
    return 2;
  }

  nlohmann::ordered_json images = nlohmann::ordered_json::array();
  int failed = 0;
  TerminalProgress progress(err);
  int done = 0;
  std::set<std::string> overlay_names;
  for (const std::string& file : args.images) {
    progress.update(++done, static_cast<int>(args.images.size()), file);
    cv::Mat image;
    try {
      image = core::loadImage(file);
    } catch (const Error& e) {
      const bool unsupported = e.code() == core::ErrorCode::ImageUnsupported;
      images.push_back(
          core::errorEntry(file, unsupported ? "image_unsupported" : "image_unreadable", e.what()));
      progress.finish();
      err << "fingerjoint-cli detect: " << e.what() << "\n";
      ++failed;
      continue;
    }
    const core::DetectionResult result = detector.detect(image);
    if (result.status == core::Status::Error) {
      progress.finish();
      err << "fingerjoint-cli detect: " << file << ": " << result.error_message << "\n";
      ++failed;
    }
    images.push_back(core::resultToJson(result, file));
    if (args.overlay_dir) {
      // Inputs may share a name (from different folders, or x.png and x.jpg): the second gets
      // "_2", and so on, skipping names already taken, so that no overlay of this run replaces
      // another.
      const std::string stem = fs::path(file).stem().string();
      std::string name = stem;
      for (int n = 2; !overlay_names.insert(name).second; ++n) name = stem + "_" + std::to_string(n);
      const fs::path out = *args.overlay_dir / (name + "_overlay.png");
      try {
        core::saveImage(out, core::drawOverlay(image, result));
      } catch (const Error& e) {
        err << "fingerjoint-cli detect: " << e.what() << "\n";
        ++failed;
      }
    }
  }
  progress.finish();
  try {
    core::writeFileAtomically(args.json_out, core::jsonText(core::resultsDocument(images), 2) + "\n");
  } catch (const Error& e) {
    err << "fingerjoint-cli detect: " << e.what() << "\n";
    return 2;
  }
  return failed > 0 ? 1 : 0;
}

}  // namespace fj::cli
