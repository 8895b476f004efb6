#include "view3d/view3d_legend.h"

#include <QColor>
#include <QEvent>
#include <cmath>

namespace fj::ui {
namespace {

QString dot(Scene3d::JointState state) {
  const auto& c = Scene3d::colour(state);
  const QColor colour = QColor::fromRgbF(static_cast<float>(c[0]), static_cast<float>(c[1]),
                                         static_cast<float>(c[2]));
  return QStringLiteral("<span style=\"color:%1\">&#9679;</span>").arg(colour.name());
}

}  // namespace

View3dLegend::View3dLegend(QWidget* parent) : QLabel(parent) {
  setObjectName(QStringLiteral("View3dLegend"));
  setTextFormat(Qt::RichText);
  setWordWrap(true);
  refresh();
}

void View3dLegend::setState(const Scene3d& scene, const core::StabilityUpdate& stability) {
  const bool changed = !shown_ || stable_ != scene.stableJointCount() ||
                       settling_ != scene.settlingJointCount() ||
                       unusable_ != scene.unusableJointCount() || state_ != stability.state ||
                       std::lround(100 * progress_) != std::lround(100 * stability.progress);
  shown_ = true;
  stable_ = scene.stableJointCount();
  settling_ = scene.settlingJointCount();
  unusable_ = scene.unusableJointCount();
  state_ = stability.state;
  progress_ = stability.progress;
  if (changed) refresh();
}

void View3dLegend::clearState() {
  shown_ = false;
  refresh();
}

void View3dLegend::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) refresh();
  QLabel::changeEvent(event);
}

void View3dLegend::refresh() {
  setToolTip(
      tr("Joint colours: green, usable and held still for the hold time; yellow, usable but "
         "still settling (the hand has not been still long enough, or this joint was seen in too "
         "few frames of the hold); red, triangulated but not usable (see the detection panel). "
         "Scan targets are sent for the stable set."));
  using S = Scene3d::JointState;
  const QString gap = QStringLiteral("&nbsp;&nbsp;&nbsp;");
  if (!shown_) {
    setText(dot(S::Stable) + QLatin1Char(' ') + tr("stable") + gap + dot(S::Settling) +
            QLatin1Char(' ') + tr("settling") + gap + dot(S::Unusable) + QLatin1Char(' ') +
            tr("not usable") + QStringLiteral(" — ") + tr("no hand triangulated"));
    return;
  }
  const QString counts = dot(S::Stable) + QLatin1Char(' ') + tr("stable: %1").arg(stable_) + gap +
                         dot(S::Settling) + QLatin1Char(' ') + tr("settling: %1").arg(settling_) +
                         gap + dot(S::Unusable) + QLatin1Char(' ') +
                         tr("not usable: %1").arg(unusable_);
  QString hand;
  switch (state_) {
    case core::GuidanceState::NoHand:
      hand = tr("no hand");
      break;
    case core::GuidanceState::PartlyOutside:
      hand = tr("the hand is partly outside");
      break;
    case core::GuidanceState::WrongHand:
      hand = tr("the other hand is placed");
      break;
    case core::GuidanceState::NotAccepted:
      hand = tr("detection not accepted");
      break;
    case core::GuidanceState::Moving:
      hand = tr("moving: the hold starts again");
      break;
    case core::GuidanceState::HoldingStill:
      hand = tr("holding still, %1 %").arg(std::lround(100 * progress_));
      break;
    case core::GuidanceState::Stable:
      hand = tr("stable: scan targets ready");
      break;
  }
  setText(counts + QStringLiteral(" — ") + hand);
}

}  // namespace fj::ui
