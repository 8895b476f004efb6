#include "scan_controller.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFileInfo>
#include <QSaveFile>
#include <QStandardPaths>

#include "cv_qt.h"
#include "detector/errors.h"

namespace fj::ui {

QString sourceProblemText(int code, const QString& detail) {
  using C = core::SourceError::Code;
  switch (static_cast<C>(code)) {
    case C::NotFound:
      return ScanController::tr(
                 "No camera or file found (%1). Check the cable or the path, then retry.")
          .arg(detail);
    case C::PermissionDenied:
      return ScanController::tr(
                 "Permission denied (%1). Add the user to the 'video' group and log in again.")
          .arg(detail);
    case C::OpenFailed:
      return ScanController::tr("The source could not be opened (%1).").arg(detail);
    case C::Disconnected:
      return ScanController::tr("The camera stopped delivering images (%1). Retrying…").arg(detail);
    case C::ReadFailed:
      return ScanController::tr("A frame could not be read (%1).").arg(detail);
    case C::Empty:
      return ScanController::tr("The source holds no images (%1).").arg(detail);
  }
  return detail;
}

ScanController::ScanController(QObject* parent) : QObject(parent) {
  connect(&pipeline_, &Pipeline::frameProcessed, this, &ScanController::onFrame);
  connect(&pipeline_, &Pipeline::sourceFailed, this, &ScanController::onSourceFailed);
  connect(&pipeline_, &Pipeline::sourceEnded, this,
          [this] { emit sourceProblem(tr("The recording has ended.")); });
  connect(&pipeline_, &Pipeline::backgroundCaptured, this, [this](bool ok, const QString&) {
    if (!ok) return;
    const QString file = backgroundCacheFile();
    QDir().mkpath(QFileInfo(file).absolutePath());
    const QImage image = toQImage(pipeline_.background());
    QSaveFile out(file);
    if (out.open(QIODevice::WriteOnly) && image.save(&out, "PNG")) out.commit();
  });
  retry_timer_.setInterval(3000);
  connect(&retry_timer_, &QTimer::timeout, this, &ScanController::retrySource);
}

QString ScanController::backgroundCacheFile() const {
  // One stored empty table per source and its settings (device, requested size and rate).
  const QByteArray key =
      QCryptographicHash::hash((source_kind_ + QLatin1Char('|') + source_key_).toUtf8(),
                               QCryptographicHash::Sha1)
          .toHex();
  return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
      .filePath(QStringLiteral("backgrounds/%1.png").arg(QString::fromLatin1(key)));
}

void ScanController::startSource(SourceFactory factory, const QString& kind) {
  factory_ = std::move(factory);
  source_kind_ = kind;
  retry_timer_.stop();
  failed_ = false;
  failed_after_index_ = -1;
  std::unique_ptr<core::FrameSource> source = factory_();
  source_key_ = QString::fromStdString(source->describe());
  QImage cached;
  if (cached.load(backgroundCacheFile())) {
    pipeline_.setBackground(toMat(cached));
  } else {
    pipeline_.setBackground(cv::Mat());
  }
  pipeline_.start(std::move(source));
  session_.camera = source_key_;
}

void ScanController::retrySource() {
  if (!factory_) return;
  failed_after_index_ = -1;  // a new source counts its frames afresh
  pipeline_.start(factory_());
}

void ScanController::stopSource() {
  retry_timer_.stop();
  pipeline_.stop();
}

void ScanController::setAutoRetry(int interval_ms) {
  if (interval_ms <= 0) {
    retry_timer_.stop();
    retry_timer_.setInterval(0);
  } else {
    retry_timer_.setInterval(interval_ms);
  }
}

void ScanController::setExpectedHand(std::optional<core::Handedness> hand) {
  expected_ = hand;
  core::StabilityOptions o = pipeline_.stabilityOptions();
  o.expected_hand = hand;
  pipeline_.setStabilityOptions(o);
}

void ScanController::newSession(const QString& code, const QStringList& hands) {
  session_ = Session{};
  session_.patient_code = code;
  session_.hands = hands;
  session_.camera = pipeline_.sourceDescription();
  session_folder_.clear();
  setRecording(false);
  emit sessionChanged();
}

void ScanController::saveSession(const QString& folder) {
  const cv::Mat bg = pipeline_.background();
  if (!bg.empty()) session_.background = toQImage(bg);
  session_.detector_options_yaml = QString::fromStdString(pipeline_.detectorOptions().toYaml());
  session_.save(folder);
  session_folder_ = folder;
  emit sessionChanged();
}

void ScanController::openSession(const QString& folder) {
  Session s = Session::load(folder);
  if (!s.detector_options_yaml.isEmpty()) {
    try {
      pipeline_.setDetectorOptions(core::DetectorOptions::fromYaml(
          s.detector_options_yaml.toStdString(), folder.toStdString()));
    } catch (const core::Error& e) {
      throw SessionError(e.what());
    }
  }
  if (!s.background.isNull()) pipeline_.setBackground(toMat(s.background));
  session_ = std::move(s);
  session_folder_ = folder;
  emit sessionChanged();
}

void ScanController::setRecording(bool on) {
  recording_ = on && !session_folder_.isEmpty();
  pipeline_.setRecordingFolder(recording_ ? QDir(session_folder_).filePath(QStringLiteral("raw"))
                                          : QString());
}

void ScanController::onFrame(const ProcessedFrame& frame) {
  // A frame read before the source failed, finishing detection just after: it neither shows (it
  // would clear the failure's message) nor counts as the source's recovery.
  if (failed_ && frame.index <= failed_after_index_) return;
  if (failed_) {
    failed_ = false;
    retry_timer_.stop();
    emit sourceRecovered();
  }
  last_ = frame;
  last_image_ = toQImage(frame.image);
  if (frame.stability.became_stable) {
    session_.addStableSet(frame.result, last_image_);
    emit stableSetRecorded(static_cast<int>(session_.stable_sets.size()) - 1);
  }
  const bool ready = frame.stability.state == core::GuidanceState::Stable;
  if (ready != ready_) {
    ready_ = ready;
    emit readyToScanChanged(ready);
  }
  emit frameReady(last_image_, frame);
}

void ScanController::onSourceFailed(int code, const QString& detail) {
  failed_ = true;
  failed_after_index_ = pipeline_.lastReadIndex();
  if (ready_) {
    ready_ = false;
    emit readyToScanChanged(false);
  }
  emit sourceProblem(sourceProblemText(code, detail));
  using C = core::SourceError::Code;
  const auto c = static_cast<C>(code);
  if ((c == C::Disconnected || c == C::NotFound || c == C::OpenFailed) &&
      retry_timer_.interval() > 0 && !retry_timer_.isActive())
    retry_timer_.start();
}

}  // namespace fj::ui
