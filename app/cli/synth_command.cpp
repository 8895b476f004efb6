// fingerjoint-cli synth: writes synthetic hand images with exact ground truth (core/synth).
//
// Mono:   DIR/images/NNNN.png, DIR/backgrounds/NNNN.png, DIR/labels.json (COCO keypoints)
// Stereo: DIR/calibration.yaml, DIR/left/NNNN.png, DIR/right/NNNN.png, DIR/background_left.png,
//         DIR/background_right.png, DIR/board/left_NN.png + right_NN.png (and charuco_left_NN.png
//         + charuco_right_NN.png with --charuco), DIR/truth.json
#include <cerrno>
#include <charconv>
#include <filesystem>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "commands.h"
#include "detector/atomic_file.h"
#include "detector/errors.h"
#include "detector/image_io.h"
#include "folders.h"
#include "io/json_text.h"
#include "synth/generator.h"
#include "synth/stereo.h"
#include "synth/synth_json.h"

namespace fj::cli {
namespace {

namespace fs = std::filesystem;
using core::Error;

struct BadArgument {
  std::string message;
};

long long parseInteger(const std::string& text, const std::string& option, long long lo,
                       long long hi) {
  long long v = 0;
  const char* b = text.data();
  const char* e = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(b, e, v);
  if (text.empty() || ec != std::errc() || ptr != e)
    throw BadArgument{option + " must be an integer, got '" + text + "'"};
  if (v < lo || v > hi)
    throw BadArgument{option + " must be between " + std::to_string(lo) + " and " +
                      std::to_string(hi) + ", got " + text};
  return v;
}

std::uint64_t parseSeed(const std::string& text) {
  std::uint64_t v = 0;
  const char* e = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), e, v);
  if (text.empty() || ec != std::errc() || ptr != e)
    throw BadArgument{"--seed must be a non-negative integer, got '" + text + "'"};
  return v;
}

std::string shortNumber(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

double parseReal(const std::string& text, const std::string& option, double lo, double hi) {
  double v = 0.0;
  const char* e = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), e, v);
  if (text.empty() || ec != std::errc() || ptr != e)
    throw BadArgument{option + " must be a number, got '" + text + "'"};
  if (!(v >= lo && v <= hi))
    throw BadArgument{option + " must be between " + shortNumber(lo) + " and " + shortNumber(hi) +
                      ", got " + text};
  return v;
}

cv::Size parseSize(const std::string& text) {
  const std::size_t x = text.find_first_of("xX");
  if (x == std::string::npos)
    throw BadArgument{"--size must look like WIDTHxHEIGHT (e.g. 1024x768), got '" + text + "'"};
  const long long w = parseInteger(text.substr(0, x), "--size width", 64, 8192);
  const long long h = parseInteger(text.substr(x + 1), "--size height", 64, 8192);
  return {static_cast<int>(w), static_cast<int>(h)};
}

core::TableChoice parseTable(const std::string& text) {
  if (text == "dark") return core::TableChoice::Dark;
  if (text == "light") return core::TableChoice::Light;
  if (text == "mixed") return core::TableChoice::Mixed;
  throw BadArgument{"--table must be dark, light or mixed, got '" + text + "'"};
}

std::string numbered(int i, int width) {
  std::string s = std::to_string(i);
  return std::string(s.size() < static_cast<std::size_t>(width) ? width - s.size() : 0, '0') + s;
}

// A folder the rendering writes into: created, and probed, as it must be writable before hours of
// rendering start.
void makeWritableFolder(const fs::path& dir) {
  makeFolder(dir);
  const fs::path probe = dir / ".fingerjoint-write-test";
  core::writeFileAtomically(probe, "");
  std::error_code ec;
  fs::remove(probe, ec);
}

}  // namespace

int runSynth(const SynthArgs& args, std::ostream& out, std::ostream& err) {
  core::SynthOptions options;
  int count = 0, boards = 0;
  try {
    count = static_cast<int>(parseInteger(args.count, "--count", 1, 1000000));
    options.seed = parseSeed(args.seed);
    options.image_size = parseSize(args.size);
    options.table = parseTable(args.table);
    options.motion_blur_probability = parseReal(args.motion_blur, "--motion-blur", 0.0, 1.0);
    options.noise_sigma = parseReal(args.noise, "--noise", 0.0, 50.0);
    options.hand.touching_probability = parseReal(args.touching, "--touching", 0.0, 1.0);
    options.partial_probability = parseReal(args.partial, "--partial", 0.0, 1.0);
    boards = static_cast<int>(parseInteger(args.boards, "--boards", 0, 99));
    if (args.charuco && !core::charucoAvailable())
      throw BadArgument{"--charuco needs OpenCV's aruco module, which this build lacks"};
    if (args.out.empty()) throw BadArgument{"--out must name a folder"};
    // A set written over another would replace its labels and leave its other frames behind.
    std::error_code ec;
    if (!args.overwrite && fs::is_directory(args.out, ec)) {
      const bool empty = fs::is_empty(args.out, ec);
      if (ec)
        throw BadArgument{"--out " + args.out.string() +
                          ": cannot read the folder: " + ec.message()};
      if (!empty)
        throw BadArgument{"--out " + args.out.string() +
                          " is not empty: name a new folder, or add --overwrite to write into "
                          "it (files of the same names are replaced, others stay)"};
    }
    options.check();
  } catch (const BadArgument& e) {
    err << "fingerjoint-cli synth: " << e.message << "\n";
    return 2;
  } catch (const Error& e) {
    err << "fingerjoint-cli synth: " << e.what() << "\n";
    return 2;
  }
#if defined(__GLIBC__)
  // Keep freed image buffers in the heap: on virtual machines where page faults are expensive,
  // returning and re-faulting ~40 MB per frame costs more than rendering it.
  mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, 512 * 1024 * 1024);
#endif

  const fs::path& dir = args.out;
  const int digits = std::max(4, static_cast<int>(std::to_string(count).size()));
  core::SynthRunInfo run;
  run.seed = options.seed;
  run.image_size = options.image_size;
  run.table = args.table;
  run.motion_blur_probability = options.motion_blur_probability;
  run.noise_sigma = options.noise_sigma;
  try {
    if (!args.stereo) {
      makeWritableFolder(dir / "images");
      makeWritableFolder(dir / "backgrounds");
      run.mode = args.sequence ? "sequence" : "mono";
      std::unique_ptr<core::SynthGenerator> gen;
      std::unique_ptr<core::StillSequence> seq;
      if (args.sequence)
        seq = std::make_unique<core::StillSequence>(options);
      else
        gen = std::make_unique<core::SynthGenerator>(options);
      std::vector<core::SynthLabelEntry> entries;
      for (int i = 0; i < count; ++i) {
        const core::SynthFrame f = seq ? seq->frame(i) : gen->frame(i);
        const std::string name = numbered(i + 1, digits) + ".png";
        core::saveImage(dir / "images" / name, f.image);
        core::saveImage(dir / "backgrounds" / name, f.background);
        core::SynthLabelEntry e;
        e.id = i + 1;
        e.file_name = name;
        e.background = "backgrounds/" + name;  // relative to labels.json, as in ../shared/data
        e.subject_id = "synth-" + std::to_string(options.seed) + "-" +
                       (args.sequence ? std::string("still") : numbered(i + 1, digits));
        e.size = options.image_size;
        e.frame_index = i;
        e.truth = f.truth;
        entries.push_back(std::move(e));
      }
      core::cocoLabels(entries, run).save(dir / "labels.json");
      out << "fingerjoint-cli synth: wrote " << count << " images, their backgrounds and "
          << (dir / "labels.json").string() << "\n";
      return 0;
    }

    run.mode = args.sequence ? "stereo_sequence" : "stereo";
    makeWritableFolder(dir / "left");
    makeWritableFolder(dir / "right");
    if (boards > 0) makeWritableFolder(dir / "board");
    const core::StereoGenerator gen(options);
    gen.calibration().save(dir / "calibration.yaml");
    core::saveImage(dir / "background_left.png", gen.backgroundLeft());
    core::saveImage(dir / "background_right.png", gen.backgroundRight());
    std::vector<core::StereoPairEntry> pairs;
    for (int i = 0; i < count; ++i) {
      core::StereoPairEntry p;
      p.id = i + 1;
      const std::string name = numbered(i + 1, digits) + ".png";
      p.left = "left/" + name;
      p.right = "right/" + name;
      p.frame = args.sequence ? gen.stillPair(i) : gen.pair(i);
      core::saveImage(dir / p.left, p.frame.left);
      core::saveImage(dir / p.right, p.frame.right);
      p.frame.left.release();
      p.frame.right.release();
      p.frame.left_part.release();
      p.frame.right_part.release();
      pairs.push_back(std::move(p));
    }
    std::vector<core::BoardEntry> board_entries;
    for (int kind = 0; kind < (args.charuco ? 2 : 1); ++kind) {
      const std::string prefix = kind == 0 ? "" : "charuco_";
      for (int i = 0; i < boards; ++i) {
        core::BoardEntry b;
        b.view = gen.board(i + 100 * kind,
                           kind == 0 ? core::BoardKind::Chessboard : core::BoardKind::Charuco);
        b.left = "board/" + prefix + "left_" + numbered(i + 1, 2) + ".png";
        b.right = "board/" + prefix + "right_" + numbered(i + 1, 2) + ".png";
        core::saveImage(dir / b.left, b.view.left);
        core::saveImage(dir / b.right, b.view.right);
        b.view.left.release();
        b.view.right.release();
        board_entries.push_back(std::move(b));
      }
    }
    core::writeFileAtomically(
        dir / "truth.json",
        core::jsonText(core::stereoTruth(pairs, board_entries, run, "calibration.yaml",
                                         "background_left.png", "background_right.png"),
                       1) +
            "\n");
    out << "fingerjoint-cli synth: wrote " << count << " stereo pairs, " << board_entries.size()
        << " board pairs, calibration.yaml and " << (dir / "truth.json").string() << "\n";
    return 0;
  } catch (const Error& e) {
    err << "fingerjoint-cli synth: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace fj::cli
