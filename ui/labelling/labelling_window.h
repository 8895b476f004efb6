// The labelling tool in a window of its own, as any host would hold it: LabellingWidget as the
// central widget, its menus in the menu bar, its messages in the status bar, its title in the
// window title, and no closing while something would be lost. The fingerjoint application can open
// it from a menu or take LabellingWidget into its own window the same way.
#pragma once

#include <QMainWindow>

namespace fj::ui {

class LabellingWidget;

class LabellingWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit LabellingWindow(QWidget* parent = nullptr);
  LabellingWidget* labelling() const { return labelling_; }

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  LabellingWidget* labelling_;
};

}  // namespace fj::ui
