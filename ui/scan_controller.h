// The scanning workflow behind the main window (Qt, no widgets): owns the pipeline and the
// session, records the joint set when the hand becomes stable, and tells the views what happened.
#pragma once

#include <QImage>
#include <QObject>
#include <QTimer>
#include <functional>
#include <memory>
#include <optional>

#include "pipeline.h"
#include "session.h"

namespace fj::ui {

class ScanController : public QObject {
  Q_OBJECT
 public:
  using SourceFactory = std::function<std::unique_ptr<core::FrameSource>()>;

  explicit ScanController(QObject* parent = nullptr);

  Pipeline& pipeline() { return pipeline_; }
  Session& session() { return session_; }
  const Session& session() const { return session_; }
  QString sessionFolder() const { return session_folder_; }

  // Starts a source; `factory` is kept so that a failed camera can be retried.
  void startSource(SourceFactory factory, const QString& kind);
  QString sourceKind() const { return source_kind_; }
  void retrySource();
  void stopSource();
  // Automatic retry after a live source failed, every `interval_ms` (0 switches it off).
  void setAutoRetry(int interval_ms);

  void setExpectedHand(std::optional<core::Handedness> hand);
  std::optional<core::Handedness> expectedHand() const { return expected_; }

  void newSession(const QString& patient_code, const QStringList& hands);
  void saveSession(const QString& folder);  // throws SessionError
  void openSession(const QString& folder);  // throws SessionError
  void setRecording(bool on);               // raw frames into <session>/raw/
  bool recording() const { return recording_; }

  const ProcessedFrame& last() const { return last_; }
  QImage lastImage() const { return last_image_; }
  bool readyToScan() const { return ready_; }

 signals:
  void frameReady(const QImage& image, const fj::ui::ProcessedFrame& frame);
  void readyToScanChanged(bool ready);
  void stableSetRecorded(int index);
  void sourceProblem(const QString& message);  // translated, for the status bar and the view
  void sourceRecovered();
  void sessionChanged();

 private:
  void onFrame(const ProcessedFrame& frame);
  QString backgroundCacheFile() const;
  void onSourceFailed(int code, const QString& detail);

  Pipeline pipeline_;
  Session session_;
  QString session_folder_;
  SourceFactory factory_;
  QString source_kind_;
  QString source_key_;
  std::optional<core::Handedness> expected_;
  ProcessedFrame last_;
  QImage last_image_;
  bool ready_ = false;
  bool recording_ = false;
  bool failed_ = false;
  long long failed_after_index_ = -1;  // the source's last frame read before it failed
  QTimer retry_timer_;
};

// A translated sentence for a source failure.
QString sourceProblemText(int code, const QString& detail);

}  // namespace fj::ui
