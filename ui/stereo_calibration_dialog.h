// The stereo calibration wizard: a folder of board pairs and the board's description in, the
// calibration running with a progress bar, then the RMS errors and the rejected pairs, and
// "Save..." to write the calibration (OpenCV YAML, atomically), which the caller may then load.
#pragma once

#include <QDialog>

#include "calibration_runner.h"

class QLineEdit;
class QPlainTextEdit;
class QProgressBar;
class QPushButton;

namespace fj::ui {

class StereoCalibrationDialog : public QDialog {
  Q_OBJECT
 public:
  explicit StereoCalibrationDialog(QWidget* parent = nullptr);

  CalibrationRunner& runner() { return runner_; }
  void setPairsFolder(const QString& folder);
  void setBoard(const QString& board);
  void run();
  // Writes the last calibration to `path`; returns an empty string or the reason.
  QString saveTo(const QString& path);
  QString reportText() const;

 signals:
  void calibrationSaved(const QString& path);

 protected:
  void reject() override;  // cancels a running calibration first

 private:
  void onFinished(bool ok, const QString& message);
  void save();

  CalibrationRunner runner_;
  QLineEdit* folder_ = nullptr;
  QLineEdit* board_ = nullptr;
  QLineEdit* table_pair_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QPlainTextEdit* report_ = nullptr;
  QPushButton* run_ = nullptr;
  QPushButton* save_ = nullptr;
};

}  // namespace fj::ui
