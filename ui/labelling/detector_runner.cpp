#include "labelling/detector_runner.h"

#include <QFile>
#include <QFutureWatcher>
#include <QtConcurrent/QtConcurrentRun>

#include "detector/detector.h"
#include "detector/errors.h"
#include "detector/image_io.h"

namespace fj::ui::labelling {
namespace {

struct Outcome {
  core::DetectionResult result;
  QString problem;
};

}  // namespace

DetectorRunner::DetectorRunner(QObject* parent) : QObject(parent) {
  // Suggestions are wanted even where verification would reject the hand: the annotator judges.
  options_.verification.enabled = false;
}

DetectorRunner::~DetectorRunner() = default;

int DetectorRunner::start(const QString& tag, const cv::Mat& image,
                          const QString& background_path) {
  const int job = next_job_++;
  ++running_;
  const core::DetectorOptions options = options_;
  const cv::Mat frame = image.clone();
  const std::string background = QFile::encodeName(background_path).toStdString();
  auto* watcher = new QFutureWatcher<Outcome>(this);
  connect(watcher, &QFutureWatcher<Outcome>::finished, this, [this, watcher, job, tag] {
    --running_;
    const Outcome o = watcher->result();
    watcher->deleteLater();
    emit finished(job, tag, o.result, o.problem);
  });
  watcher->setFuture(QtConcurrent::run([options, frame, background]() {
    Outcome o;
    try {
      core::Detector detector(options);
      if (!background.empty()) detector.setBackground(core::loadImage(background));
      o.result = detector.detect(frame);
      if (o.result.status == core::Status::Error)
        o.problem = QString::fromStdString(o.result.error_message);
    } catch (const core::Error& e) {
      o.problem = QString::fromStdString(e.what());
      o.result.status = core::Status::Error;
    }
    return o;
  }));
  return job;
}

}  // namespace fj::ui::labelling
