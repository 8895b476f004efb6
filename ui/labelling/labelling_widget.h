// The labelling tool as one self-contained widget, to be embedded as a mode of the fingerjoint
// application (or shown in any QMainWindow). It owns its toolbar, its menus (as QActions the host
// adds to its menu bar) and its undo stack; it reports transient status text through a signal and
// answers maybeSave() before the host closes. Its keys work while the focus is inside it.
//
// What the host window does:
//   auto* labelling = new fj::ui::LabellingWidget;            // e.g. a page of a QStackedWidget
//   for (QMenu* m : labelling->menus()) menuBar()->addMenu(m);  // or pick actions from actions()
//   connect(labelling, &LabellingWidget::statusMessage, statusBar(), ...);
//   closeEvent: if (!labelling->maybeSave()) event->ignore();
//   labelling->openDataset(folder);                           // or let the user use Ctrl+O
#pragma once

#include <QList>
#include <QString>
#include <QWidget>
#include <memory>

#include "detector/detector_options.h"
#include "io/coco.h"

class QAction;
class QMenu;
class QToolBar;
class QUndoStack;

namespace fj::ui {

class LabellingPrompts;
namespace labelling {
class LabelCanvas;
}

class LabellingWidget : public QWidget {
  Q_OBJECT

 public:
  explicit LabellingWidget(QWidget* parent = nullptr);
  ~LabellingWidget() override;

  // Opens a dataset folder (with images/), an images folder or a labels .json (see
  // LabelDocument::open). Asks first when unsaved changes would be lost. Returns false when
  // nothing was opened.
  bool openDataset(const QString& path, const QString& labels_file = {});
  QString imagesFolder() const;
  QString labelsFile() const;  // empty while no labels file is chosen

  // --- For the host window
  // Every action is also in QWidget::actions() (object names "labelling.*"); their shortcuts work
  // while the focus is inside this widget.
  enum class ActionGroup { Labels, Edit, Point, Go, View };
  // One group's actions in menu order, separators included (as separator actions).
  QList<QAction*> actionsOf(ActionGroup group) const;
  // The same groups as ready menus "Labels", "Edit", "Point", "Go", "View" (owned by this widget).
  QList<QMenu*> menus() const;
  // The toolbar shown at the top of this widget; a host may move it into its own toolbar area.
  QToolBar* toolBar() const;
  QUndoStack* undoStack() const;
  // True when the host may close or switch away: everything is on disk, or the user chose to
  // discard or to save elsewhere. Asks only when something would be lost.
  bool maybeSave();
  bool isSaved() const;
  // "Saved to …" / "Not saved: …"
  QString saveStatusText() const;
  // Options for pre-fill and the detector comparison (verification is always switched off for
  // pre-fill: the annotator judges the suggestions).
  void setDetectorOptions(const core::DetectorOptions& options);
  // Replaces the dialogs (tests install scripted answers). Takes ownership.
  void setPrompts(std::unique_ptr<LabellingPrompts> prompts);

  // --- Navigation and state (also used by tests)
  int imageCount() const;
  int currentImage() const;  // row in folder order, -1 when none
  void setCurrentImage(int row);
  QString currentFileName() const;
  int currentPoint() const;  // layout index, -1 when every point is placed
  void setCurrentPoint(int keypoint);
  core::ImageLabels labels(int row) const;
  int suggestionCount() const;  // on the image on screen
  bool detectorRunning() const;
  labelling::LabelCanvas* canvas() const;

 signals:
  void statusMessage(const QString& text);  // transient, for a status bar
  void titleChanged(const QString& title);  // "Hand_0003.jpg – labels.json", "*" when not saved
  void saveStateChanged(bool saved);

 protected:
  void showEvent(QShowEvent* event) override;

 private:
  class Private;
  std::unique_ptr<Private> d;
};

}  // namespace fj::ui
