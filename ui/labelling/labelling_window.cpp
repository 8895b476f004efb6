#include "labelling/labelling_window.h"

#include <QCloseEvent>
#include <QMenuBar>
#include <QStatusBar>

#include "labelling/labelling_widget.h"

namespace fj::ui {

LabellingWindow::LabellingWindow(QWidget* parent)
    : QMainWindow(parent), labelling_(new LabellingWidget(this)) {
  setObjectName("labelling.window");
  setCentralWidget(labelling_);
  for (QMenu* m : labelling_->menus()) menuBar()->addMenu(m);
  connect(labelling_, &LabellingWidget::statusMessage, this,
          [this](const QString& text) { statusBar()->showMessage(text, 8000); });
  auto title = [this](const QString& t) {
    setWindowTitle(t.isEmpty() ? tr("FingerJoint Labelling")
                               : tr("%1 – FingerJoint Labelling").arg(t));
  };
  connect(labelling_, &LabellingWidget::titleChanged, this, title);
  title({});
  resize(1440, 900);
}

void LabellingWindow::closeEvent(QCloseEvent* event) {
  if (labelling_->maybeSave())
    event->accept();
  else
    event->ignore();
}

}  // namespace fj::ui
