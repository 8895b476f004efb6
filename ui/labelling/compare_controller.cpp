#include "labelling/compare_controller.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>

#include "detector/errors.h"
#include "labelling/compare_panel.h"
#include "labelling/label_canvas.h"
#include "labelling/label_document.h"
#include "labelling/label_edits.h"
#include "labelling/labelling_prompts.h"
#include "io/json_text.h"

namespace fj::ui::labelling {

CompareController::CompareController(const LabelDocument* doc, ComparePanel* panel,
                                     LabelCanvas* canvas, QWidget* dialog_parent, QObject* parent)
    : QObject(parent), doc_(doc), panel_(panel), canvas_(canvas), dialog_parent_(dialog_parent) {
  connect(panel_, &ComparePanel::sourceChanged, this, [this] {
    if (panel_->source() == ComparePanel::Source::LabelsFile && !other_) chooseOtherFile();
    emit changed();
  });
  connect(panel_, &ComparePanel::chooseFileRequested, this, [this] { chooseOtherFile(); });
  connect(panel_, &ComparePanel::reportRequested, this, [this] { computeReport(); });
  connect(panel_, &ComparePanel::saveReportRequested, this, [this] { saveReport(); });
}

void CompareController::setActive(bool on) {
  active_ = on;
  if (!on) canvas_->setComparison(std::nullopt);
  emit changed();
}

void CompareController::reset() {
  other_.reset();
  other_path_.clear();
  report_.reset();
  panel_->setOtherFile({});
  panel_->setReport(std::nullopt, {});
  if (panel_->source() == ComparePanel::Source::LabelsFile)
    panel_->setSource(ComparePanel::Source::Detector);
}

void CompareController::update(int row, PointSet set, const core::DetectionResult* detection) {
  if (!active_ || row < 0) {
    canvas_->setComparison(std::nullopt);
    if (row < 0) panel_->setImageComparison(std::nullopt, {});
    return;
  }
  const core::ImageLabels here = doc_->state(row).labels;
  const QString name = doc_->fileName(row);
  const QString colours =
      tr("Lines: from each label here to the other point, green < 0.25 FW, amber < 0.5 FW, red "
         "beyond.");
  if (panel_->source() == ComparePanel::Source::Detector) {
    if (!detection) {
      canvas_->setComparison(std::nullopt);
      panel_->setImageComparison(std::nullopt, tr("Running the detector…"));
      emit detectionWanted();
      return;
    }
    const auto c = core::compareImages(
        here, comparable(core::labelsFromDetection(*detection, here), here, set));
    canvas_->setComparison(c);
    QString status =
        tr("Crosses: the detector (%1). %2")
            .arg(QString::fromStdString(std::string(core::toString(detection->status))), colours);
    if (c.finger_width_px <= 0) status += tr(" No finger width: errors in px only.");
    panel_->setImageComparison(c, status);
    return;
  }
  if (!other_) {
    canvas_->setComparison(std::nullopt);
    panel_->setImageComparison(std::nullopt, tr("Choose a second labels file."));
    return;
  }
  const core::ImageLabels* b = other_->find(name.toStdString());
  if (!b)  // the same photo under another extension or folder ("a.jpg" against "images/a.png")
    for (const auto& im : other_->images)
      if (QFileInfo(QString::fromStdString(im.file_name)).completeBaseName() ==
          QFileInfo(name).completeBaseName())
        b = &im;
  if (!b) {
    canvas_->setComparison(std::nullopt);
    panel_->setImageComparison(std::nullopt,
                               tr("%1 is not in %2").arg(name, QFileInfo(other_path_).fileName()));
    return;
  }
  const auto c = core::compareImages(here, comparable(*b, here, set));
  canvas_->setComparison(c);
  panel_->setImageComparison(
      c, tr("Crosses: %1 (B). %2").arg(QFileInfo(other_path_).fileName(), colours));
}

void CompareController::chooseOtherFile() {
  const QString file = prompts_->openFile(dialog_parent_, tr("Second Labels File"), doc_->rootDir(),
                                          tr("Labels (*.json)"));
  if (file.isEmpty()) {
    if (!other_) panel_->setSource(ComparePanel::Source::Detector);
    return;
  }
  try {
    other_ = core::loadLabelsOrDetections(QFile::encodeName(file).toStdString());
    other_path_ = file;
    panel_->setOtherFile(file);
    report_.reset();
    panel_->setReport(std::nullopt, {});
  } catch (const core::Error& e) {
    prompts_->error(dialog_parent_, tr("Cannot Compare"),
                    tr("%1 cannot be read:\n\n%2")
                        .arg(QDir::toNativeSeparators(file), QString::fromStdString(e.what())));
    if (!other_) panel_->setSource(ComparePanel::Source::Detector);
    return;
  }
  emit changed();
}

void CompareController::computeReport() {
  if (!other_) {
    chooseOtherFile();
    if (!other_) return;
  }
  report_ = core::compareLabels(doc_->dataset(), *other_);
  const QString a =
      doc_->labelsPath().isEmpty() ? tr("these labels") : QFileInfo(doc_->labelsPath()).fileName();
  panel_->setReport(
      report_, tr("%1 (A) against %2 (B): %n image(s) in both.", "", int(report_->images.size()))
                   .arg(a, QFileInfo(other_path_).fileName()));
}

void CompareController::saveReport() {
  if (!report_) return;
  const QString file = prompts_->saveFile(dialog_parent_, tr("Save the Report"),
                                          QDir(doc_->rootDir()).filePath("compare-labels.json"),
                                          tr("JSON (*.json)"));
  if (file.isEmpty()) return;
  const std::string text =
      core::jsonText(core::comparisonToJson(*report_, doc_->labelsPath().toStdString(),
                                            other_path_.toStdString()),
                     2) +
      "\n";
  QSaveFile f(file);
  if (!f.open(QIODevice::WriteOnly) || f.write(text.data(), qint64(text.size())) < 0 ||
      !f.commit()) {
    prompts_->error(dialog_parent_, tr("Report Not Saved"),
                    tr("%1 could not be written: %2").arg(file, f.errorString()));
    return;
  }
  emit message(tr("Report saved to %1").arg(QDir::toNativeSeparators(file)));
}

}  // namespace fj::ui::labelling
