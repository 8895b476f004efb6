// Runs the detector off the GUI thread (QtConcurrent), one job per request; the GUI never waits.
#pragma once

#include <QObject>
#include <QString>
#include <opencv2/core.hpp>

#include "detector/detection_result.h"
#include "detector/detector_options.h"

namespace fj::ui::labelling {

class DetectorRunner : public QObject {
  Q_OBJECT

 public:
  explicit DetectorRunner(QObject* parent = nullptr);
  ~DetectorRunner() override;

  void setOptions(const core::DetectorOptions& options) { options_ = options; }
  const core::DetectorOptions& options() const { return options_; }

  // Detects the hand in `image` (any format loadImage gives), with the empty-table frame at
  // `background_path` when it is not empty. `tag` is handed back with the result. Returns a job
  // id; results arrive through finished() in the order the jobs end.
  int start(const QString& tag, const cv::Mat& image, const QString& background_path);
  int runningJobs() const { return running_; }

 signals:
  // `problem`: why the detector could not run or what went wrong (translated), empty otherwise.
  void finished(int job, const QString& tag, const fj::core::DetectionResult& result,
                const QString& problem);

 private:
  core::DetectorOptions options_;
  int next_job_ = 1;
  int running_ = 0;
};

}  // namespace fj::ui::labelling
