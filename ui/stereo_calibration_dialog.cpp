#include "stereo_calibration_dialog.h"

#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QVBoxLayout>

#include "detector/errors.h"
#include "settings_keys.h"

namespace fj::ui {

StereoCalibrationDialog::StereoCalibrationDialog(QWidget* parent) : QDialog(parent) {
  setWindowTitle(tr("Stereo calibration"));
  QSettings settings;
  folder_ = new QLineEdit(settings.value(keys::kStereoPairsDir).toString(), this);
  auto* browse = new QPushButton(tr("Browse..."), this);
  connect(browse, &QPushButton::clicked, this, [this] {
    const QString dir =
        QFileDialog::getExistingDirectory(this, tr("Folder of board pairs"), folder_->text());
    if (!dir.isEmpty()) folder_->setText(dir);
  });
  auto* folder_row = new QHBoxLayout;
  folder_row->addWidget(folder_);
  folder_row->addWidget(browse);
  board_ =
      new QLineEdit(settings.value(keys::kStereoBoard, "chessboard:9x6:25mm").toString(), this);
  board_->setToolTip(
      tr("chessboard:COLSxROWS:SQUAREmm (inner corners) or "
         "charuco:COLSxROWS:SQUAREmm:MARKERmm[:DICT] (squares)"));
  table_pair_ = new QLineEdit(this);
  table_pair_->setPlaceholderText(tr("a pair named *table*"));
  auto* form = new QFormLayout;
  form->addRow(tr("Board pairs folder:"), folder_row);
  form->addRow(tr("Board:"), board_);
  form->addRow(tr("Pair lying on the table:"), table_pair_);

  progress_ = new QProgressBar(this);
  progress_->setRange(0, 1);
  progress_->setValue(0);
  report_ = new QPlainTextEdit(this);
  report_->setReadOnly(true);
  report_->setMinimumSize(460, 180);

  auto* buttons = new QDialogButtonBox(this);
  run_ = buttons->addButton(tr("Calibrate"), QDialogButtonBox::ActionRole);
  save_ = buttons->addButton(tr("Save..."), QDialogButtonBox::AcceptRole);
  save_->setEnabled(false);
  buttons->addButton(QDialogButtonBox::Close);
  connect(run_, &QPushButton::clicked, this, &StereoCalibrationDialog::run);
  connect(save_, &QPushButton::clicked, this, &StereoCalibrationDialog::save);
  connect(buttons, &QDialogButtonBox::rejected, this, &StereoCalibrationDialog::reject);

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(progress_);
  layout->addWidget(report_);
  layout->addWidget(buttons);

  connect(&runner_, &CalibrationRunner::progress, this,
          [this](int done, int total, const QString& what) {
            progress_->setRange(0, total);
            progress_->setValue(done);
            progress_->setFormat(what);
          });
  connect(&runner_, &CalibrationRunner::finished, this, &StereoCalibrationDialog::onFinished);
}

void StereoCalibrationDialog::setPairsFolder(const QString& folder) {
  folder_->setText(folder);
}

void StereoCalibrationDialog::setBoard(const QString& board) {
  board_->setText(board);
}

QString StereoCalibrationDialog::reportText() const {
  return report_->toPlainText();
}

void StereoCalibrationDialog::run() {
  save_->setEnabled(false);
  const QString error = runner_.start(folder_->text(), board_->text(), table_pair_->text());
  if (!error.isEmpty()) {
    report_->setPlainText(error);
    return;
  }
  QSettings settings;
  settings.setValue(keys::kStereoPairsDir, folder_->text());
  settings.setValue(keys::kStereoBoard, board_->text());
  run_->setEnabled(false);
  report_->setPlainText(tr("Calibrating..."));
}

void StereoCalibrationDialog::onFinished(bool ok, const QString& message) {
  run_->setEnabled(true);
  save_->setEnabled(ok);
  report_->setPlainText(message);
  progress_->setFormat(ok ? tr("Done") : tr("Failed"));
}

QString StereoCalibrationDialog::saveTo(const QString& path) {
  if (!runner_.report()) return tr("Nothing to save: run the calibration first.");
  try {
    runner_.report()->calibration.save(path.toStdString());
  } catch (const core::Error& e) {
    return QString::fromStdString(e.what());
  }
  emit calibrationSaved(path);
  return {};
}

void StereoCalibrationDialog::save() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Save stereo calibration"),
                                                    folder_->text() + "/calibration.yaml",
                                                    tr("Calibration (*.yaml *.yml)"));
  if (path.isEmpty()) return;
  const QString error = saveTo(path);
  if (!error.isEmpty()) QMessageBox::warning(this, windowTitle(), error);
}

void StereoCalibrationDialog::reject() {
  runner_.cancel();
  QDialog::reject();
}

}  // namespace fj::ui
