// Runs the stereo calibration (core/stereo/stereo_calibrator.h) on a folder of board pairs in a
// worker thread; progress and the outcome arrive as queued signals on the object's thread.
#pragma once

#include <QObject>
#include <QString>
#include <atomic>
#include <optional>
#include <thread>

#include "stereo/stereo_calibrator.h"

namespace fj::ui {

class CalibrationRunner : public QObject {
  Q_OBJECT
 public:
  explicit CalibrationRunner(QObject* parent = nullptr);
  ~CalibrationRunner() override;  // cancels and waits for a running calibration

  // Checks the board text ("chessboard:9x6:25mm", "charuco:10x7:25mm:18mm[:DICT]") and the
  // folder, then starts. Returns an empty string, or a sentence saying what is wrong (nothing is
  // started then). `table_pair` may be empty (a pair named *table*, else the first).
  QString start(const QString& pairs_dir, const QString& board, const QString& table_pair);
  void cancel();
  bool running() const { return running_; }
  // The last successful calibration's report.
  const std::optional<core::CalibrationReport>& report() const { return report_; }

  // A summary for people: the RMS errors, the baseline and every rejected pair with its reason.
  static QString describe(const core::CalibrationReport& report);

 signals:
  void progress(int done, int total, const QString& what);
  void finished(bool ok, const QString& message);

 private:
  void join();

  std::thread worker_;
  std::atomic<bool> cancel_{false};
  std::atomic<bool> running_{false};
  std::optional<core::CalibrationReport> report_;
};

}  // namespace fj::ui
