// Detector and guidance settings, grouped by stage, generated from DetectorOptions' parameter table
// (defaults, units and valid ranges come from there). Changes apply live.
#pragma once

#include <QDialog>
#include <functional>
#include <vector>

#include "detector/detector_options.h"
#include "stability/stability_monitor.h"

class QDoubleSpinBox;
class QCheckBox;
class QTabWidget;

namespace fj::ui {

class SettingsDialog : public QDialog {
  Q_OBJECT
 public:
  SettingsDialog(const core::DetectorOptions& detector, const core::StabilityOptions& stability,
                 QWidget* parent = nullptr);
  core::DetectorOptions detectorOptions() const { return detector_; }
  core::StabilityOptions stabilityOptions() const { return stability_; }
  QTabWidget* tabs() const { return tabs_; }

 public slots:
  void restoreDefaults();

 signals:
  void detectorOptionsChanged(const fj::core::DetectorOptions& options);
  void stabilityOptionsChanged(const fj::core::StabilityOptions& options);

 private:
  void load();

  core::DetectorOptions detector_;
  core::StabilityOptions stability_;
  QTabWidget* tabs_ = nullptr;
  std::vector<std::function<void()>> loaders_;  // refresh each editor from the options
  bool loading_ = false;
};

// Translated name of a parameter group ("segmentation" -> "Segmentation").
QString groupTitle(std::string_view group);
// Translated description of a parameter (falls back to the English text).
QString parameterDescription(const core::ParameterInfo& p);

}  // namespace fj::ui
