// The line under the 3D view that explains the joint colours: a dot in each colour with the number
// of joints drawn in it (stable, still settling, not usable) and where the hold stands. The 3D
// scene draws no text of its own beyond the joint names, so this is where the colours are named
// (translated); the tooltip says what each state means.
#pragma once

#include <QLabel>

#include "stability/stability_monitor.h"
#include "view3d/scene3d.h"

namespace fj::ui {

class View3dLegend : public QLabel {
  Q_OBJECT
 public:
  explicit View3dLegend(QWidget* parent = nullptr);

  // The counts of what `scene` shows and the hand's state of the same frame.
  void setState(const Scene3d& scene, const core::StabilityUpdate& stability);
  // No hand shown.
  void clearState();

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void refresh();

  bool shown_ = false;
  int stable_ = 0, settling_ = 0, unusable_ = 0;
  core::GuidanceState state_ = core::GuidanceState::NoHand;
  double progress_ = 0.0;
};

}  // namespace fj::ui
