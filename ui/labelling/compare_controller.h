// The compare view's logic: what the labels on screen are compared with (the detector's result or
// a second labels file), the comparison drawn on the canvas and listed in the panel, and the
// inter-annotator report over the whole dataset. The widget owns the detector runs; this asks for
// one through detectionWanted().
#pragma once

#include <QObject>
#include <QString>
#include <optional>

#include "detector/detection_result.h"
#include "io/label_compare.h"
#include "labelling/skeleton_template.h"

class QWidget;

namespace fj::ui {
class LabellingPrompts;
}

namespace fj::ui::labelling {

class ComparePanel;
class LabelCanvas;
class LabelDocument;

class CompareController : public QObject {
  Q_OBJECT

 public:
  CompareController(const LabelDocument* doc, ComparePanel* panel, LabelCanvas* canvas,
                    QWidget* dialog_parent, QObject* parent = nullptr);

  void setPrompts(LabellingPrompts* prompts) { prompts_ = prompts; }
  void setActive(bool on);
  bool active() const { return active_; }
  // Forgets the second labels file and the report (another dataset was opened).
  void reset();
  // Shows the comparison for the image on screen (`row` of the document). `detection`: the
  // detector's result for it when known, else detectionWanted() is emitted if it is needed.
  void update(int row, PointSet set, const core::DetectionResult* detection);

 signals:
  void detectionWanted();
  void changed();  // the source or the second file changed: update() again
  void message(const QString& text);

 private:
  void chooseOtherFile();
  void computeReport();
  void saveReport();

  const LabelDocument* doc_;
  ComparePanel* panel_;
  LabelCanvas* canvas_;
  QWidget* dialog_parent_;
  LabellingPrompts* prompts_ = nullptr;
  bool active_ = false;
  std::optional<core::CocoDataset> other_;
  QString other_path_;
  std::optional<core::LabelComparison> report_;
};

}  // namespace fj::ui::labelling
