// The operator's panel with the current detection: per joint position, confidence and movement,
// the handedness, the hand expected for this scan and a warning when the other hand is placed.
#pragma once

#include <QWidget>
#include <array>
#include <optional>

#include "detector/detection_result.h"
#include "stability/stability_monitor.h"

class QComboBox;
class QLabel;
class QTableWidget;

namespace fj::ui {

class DetectionPanel : public QWidget {
  Q_OBJECT
 public:
  explicit DetectionPanel(QWidget* parent = nullptr);
  void setDetection(const core::DetectionResult& result, const core::StabilityUpdate& stability);
  std::optional<core::Handedness> expectedHand() const;
  void setExpectedHand(std::optional<core::Handedness> hand);
  QString stateText() const;

 signals:
  void expectedHandChanged();

 protected:
  void changeEvent(QEvent*) override;

 private:
  void retranslate();

  std::array<QLabel*, 4> row_labels_{};
  QLabel* state_ = nullptr;
  QLabel* hand_ = nullptr;
  QLabel* warning_ = nullptr;
  QLabel* width_ = nullptr;
  QComboBox* expected_ = nullptr;
  QTableWidget* table_ = nullptr;
  std::array<cv::Point2f, 20> previous_{};
  std::array<bool, 20> had_previous_{};
};

QString guidanceStateName(core::GuidanceState s);

}  // namespace fj::ui
