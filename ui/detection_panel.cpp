#include "detection_panel.h"

#include <QComboBox>
#include <QEvent>
#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>

#include "live_view.h"
#include "palette.h"

namespace fj::ui {
namespace {

QString fingerName(core::Finger f) {
  switch (f) {
    case core::Finger::Thumb:
      return DetectionPanel::tr("Thumb");
    case core::Finger::Index:
      return DetectionPanel::tr("Index");
    case core::Finger::Middle:
      return DetectionPanel::tr("Middle");
    case core::Finger::Ring:
      return DetectionPanel::tr("Ring");
    case core::Finger::Little:
      return DetectionPanel::tr("Little");
  }
  return {};
}

constexpr core::JointKind kKinds[4] = {core::JointKind::Tip, core::JointKind::Dip,
                                       core::JointKind::Pip, core::JointKind::Mcp};

QString jointName(core::Finger f, core::JointKind k) {
  switch (k) {
    case core::JointKind::Tip:
      return DetectionPanel::tr("tip");
    case core::JointKind::Dip:
      return DetectionPanel::tr("DIP");
    case core::JointKind::Pip:
      return f == core::Finger::Thumb ? DetectionPanel::tr("IP") : DetectionPanel::tr("PIP");
    case core::JointKind::Mcp:
      return DetectionPanel::tr("MCP");
  }
  return {};
}

}  // namespace

QString guidanceStateName(core::GuidanceState s) {
  switch (s) {
    case core::GuidanceState::NoHand:
      return DetectionPanel::tr("No hand");
    case core::GuidanceState::PartlyOutside:
      return DetectionPanel::tr("Hand partly outside the working area");
    case core::GuidanceState::WrongHand:
      return DetectionPanel::tr("Wrong hand");
    case core::GuidanceState::NotAccepted:
      return DetectionPanel::tr("Detection rejected");
    case core::GuidanceState::Moving:
      return DetectionPanel::tr("Moving");
    case core::GuidanceState::HoldingStill:
      return DetectionPanel::tr("Holding still");
    case core::GuidanceState::Stable:
      return DetectionPanel::tr("Stable — ready to scan");
  }
  return {};
}

DetectionPanel::DetectionPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  auto* form = new QFormLayout;
  state_ = new QLabel(this);
  hand_ = new QLabel(this);
  width_ = new QLabel(this);
  expected_ = new QComboBox(this);
  expected_->addItems({QString(), QString(), QString()});
  warning_ = new QLabel(this);
  warning_->setStyleSheet(QStringLiteral("QLabel { color: #E69F00; font-weight: bold; }"));
  warning_->setWordWrap(true);
  for (int i = 0; i < 4; ++i) row_labels_[i] = new QLabel(this);
  form->addRow(row_labels_[0], state_);
  form->addRow(row_labels_[1], hand_);
  form->addRow(row_labels_[2], expected_);
  form->addRow(row_labels_[3], width_);
  layout->addLayout(form);
  layout->addWidget(warning_);
  table_ = new QTableWidget(20, 5, this);
  table_->verticalHeader()->setVisible(false);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionMode(QAbstractItemView::NoSelection);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  for (int f = 0; f < core::kFingerCount; ++f)
    for (int k = 0; k < 4; ++k)
      for (int c = 0; c < 5; ++c) table_->setItem(f * 4 + k, c, new QTableWidgetItem);
  // The thumb has no DIP (its IP is in the PIP's row): its row stays hidden.
  table_->setRowHidden(core::idx(core::Finger::Thumb) * 4 + 1, true);
  layout->addWidget(table_, 1);
  connect(expected_, &QComboBox::currentIndexChanged, this, &DetectionPanel::expectedHandChanged);
  retranslate();
}

void DetectionPanel::retranslate() {
  row_labels_[0]->setText(tr("State:"));
  row_labels_[1]->setText(tr("Hand:"));
  row_labels_[2]->setText(tr("Expected hand:"));
  row_labels_[3]->setText(tr("Finger width:"));
  expected_->setItemText(0, tr("Either"));
  expected_->setItemText(1, tr("Left"));
  expected_->setItemText(2, tr("Right"));
  table_->setHorizontalHeaderLabels(
      {tr("Joint"), tr("x (px)"), tr("y (px)"), tr("Confidence"), tr("Moved (px)")});
  for (core::Finger f : core::kAllFingers)
    for (int k = 0; k < 4; ++k) {
      QTableWidgetItem* item = table_->item(core::idx(f) * 4 + k, 0);
      item->setText(fingerName(f) + QLatin1Char(' ') + jointName(f, kKinds[k]));
      item->setForeground(fingerColor(f));
    }
}

void DetectionPanel::changeEvent(QEvent* e) {
  if (e->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(e);
}

std::optional<core::Handedness> DetectionPanel::expectedHand() const {
  switch (expected_->currentIndex()) {
    case 1:
      return core::Handedness::Left;
    case 2:
      return core::Handedness::Right;
    default:
      return std::nullopt;
  }
}

void DetectionPanel::setExpectedHand(std::optional<core::Handedness> hand) {
  expected_->setCurrentIndex(!hand ? 0 : (*hand == core::Handedness::Left ? 1 : 2));
}

QString DetectionPanel::stateText() const {
  return state_->text();
}

void DetectionPanel::setDetection(const core::DetectionResult& r, const core::StabilityUpdate& s) {
  state_->setText(guidanceStateName(s.state));
  hand_->setText(r.hand == core::Handedness::Left    ? tr("Left")
                 : r.hand == core::Handedness::Right ? tr("Right")
                                                     : tr("—"));
  width_->setText(r.finger_width_px > 0 ? tr("%1 px").arg(r.finger_width_px, 0, 'f', 1) : tr("—"));
  const auto expected = expectedHand();
  if (expected && r.hand != core::Handedness::Unknown && r.hand != *expected)
    warning_->setText(*expected == core::Handedness::Left
                          ? tr("The right hand is placed, but this scan is for the left hand.")
                          : tr("The left hand is placed, but this scan is for the right hand."));
  else if (r.status == core::Status::Rejected && !r.reasons.empty())
    warning_->setText(reasonText(r.reasons.front()));
  else
    warning_->clear();
  const bool joints = r.hasJoints();
  for (core::Finger f : core::kAllFingers)
    for (int k = 0; k < 4; ++k) {
      const int row = core::idx(f) * 4 + k;
      const core::Keypoint& kp = r.fingers[core::idx(f)].joint(kKinds[k]);
      const bool ok = joints && kp.valid;
      table_->item(row, 1)->setText(ok ? QString::number(kp.pos.x, 'f', 1) : QString());
      table_->item(row, 2)->setText(ok ? QString::number(kp.pos.y, 'f', 1) : QString());
      table_->item(row, 3)->setText(ok ? QString::number(kp.confidence, 'f', 2) : QString());
      if (ok && had_previous_[row]) {
        const double moved = cv::norm(kp.pos - previous_[row]);
        table_->item(row, 4)->setText(QString::number(moved, 'f', 1));
      } else {
        table_->item(row, 4)->setText(QString());
      }
      had_previous_[row] = ok;
      if (ok) previous_[row] = kp.pos;
    }
}

}  // namespace fj::ui
