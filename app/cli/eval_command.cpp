#include <cmath>
#include <cstdio>
#include <exception>
#include <ostream>

#include "charts/eval_charts.h"
#include "commands.h"
#include "detector/errors.h"
#include "eval/report.h"
#include "eval/runner.h"
#include "progress.h"

namespace fj::cli {

namespace {

std::string percent(double share) {
  if (!std::isfinite(share)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f%%", 100.0 * share);
  return buf;
}

}  // namespace

int runEval(const EvalArgs& args, std::ostream& out, std::ostream& err) {
  const char* prefix = "fingerjoint-cli eval: ";
  if (args.worst < 0) {
    err << prefix << "--worst must not be negative\n";
    return 2;
  }
  core::EvalConfig config;
  config.labels = args.labels;
  config.images_dir = args.images_dir;
  config.background = args.background;
  config.options_file = args.options_file;
  config.verify = !args.no_verify;
  config.boxes = args.boxes;
  config.subjects = args.subjects;
  config.split_by = args.split_by;
  config.backgrounds_dir = args.backgrounds_dir;
  config.sequence = args.sequence;
  config.worst_count = args.worst;

  core::EvalRun run;
  TerminalProgress progress(err);
  try {
    core::prepareReportFolder(args.report_dir);
    run = core::runEvaluation(config, [&](int done, int total, const std::string& file) {
      progress.update(done, total, file);
    });
    progress.finish();
  } catch (const core::Error& e) {
    progress.finish();
    err << prefix << e.what() << "\n";
    return 2;
  }

  core::ReportFiles files;
  try {
    core::removeEarlierRunOutputs(args.report_dir);
    files.overlays = core::writeWorstOverlays(run, args.report_dir, &files.notes);
  } catch (const core::Error& e) {
    err << prefix << e.what() << "\n";
    return 2;
  }
  if (!args.no_plots) {
    try {
      files.plots = ui::writeEvaluationCharts(run, args.report_dir);
    } catch (const core::Error& e) {
      err << prefix << e.what() << "\n";
      return 2;
    } catch (const std::exception& e) {
      files.notes.push_back(std::string("plots not drawn: ") + e.what());
      err << prefix << "plots not drawn: " << e.what() << "\n";
    }
  }
  try {
    core::writeReport(run, files, args.report_dir);
  } catch (const core::Error& e) {
    err << prefix << e.what() << "\n";
    return 2;
  }

  const core::EvalSummary& s = run.summary;
  for (const core::ImageEval& im : run.images)
    if (!im.evaluated()) err << prefix << im.error << "\n";
  out << "evaluated " << s.evaluated << " of " << s.images_listed << " images (" << s.missing
      << " missing, " << s.errors << " errors): " << s.accepted << " accepted, " << s.rejected
      << " rejected, " << s.no_hand << " without a hand\n";
  out << "points: " << s.overall.detected << " of " << s.overall.labelled << " detected ("
      << percent(s.overall.detection_rate) << "), within 0.25 FW "
      << percent(s.overall.d.within_0_25fw) << ", within 0.5 FW "
      << percent(s.overall.d.within_0_5fw) << ", within 30 px " << percent(s.overall.d.within_30px)
      << "\n";
  if (s.boxes)
    out << "fingertips in a person-drawn box: " << percent(s.boxes->share_of_detected)
        << " of detected (" << s.boxes->tips_in_box << " of " << s.boxes->tips_detected << ")\n";
  out << "report: " << (args.report_dir / "report.md").string() << "\n";
  return s.missing + s.errors > 0 ? 1 : 0;
}

}  // namespace fj::cli
