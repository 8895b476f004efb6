#include "settings_dialog.h"

#include <QCheckBox>
#include <QCoreApplication>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QScrollArea>
#include <QSpinBox>
#include <QTabWidget>
#include <QVBoxLayout>
#include <cmath>

#include "detector/errors.h"

namespace fj::ui {

QString groupTitle(std::string_view group) {
  if (group == "segmentation") return SettingsDialog::tr("Segmentation");
  if (group == "hand_frame") return SettingsDialog::tr("Centre and rotation");
  if (group == "tips_gaps") return SettingsDialog::tr("Tips and gaps");
  if (group == "joints") return SettingsDialog::tr("Joints");
  if (group == "verification") return SettingsDialog::tr("Verification");
  return QString::fromUtf8(group.data(), static_cast<int>(group.size()));
}

QString parameterDescription(const core::ParameterInfo& p) {
  // The English descriptions live in core (Qt-free); their translations are listed for lupdate in
  // detector_option_strings.cpp under the context "DetectorOptions".
  return QCoreApplication::translate("DetectorOptions", p.description.c_str());
}

namespace {

QString unitSuffix(const std::string& unit) {
  if (unit.empty() || unit == "ratio" || unit == "fraction") return {};
  return QStringLiteral(" ") + QString::fromStdString(unit);
}

int decimalsFor(const core::ParameterInfo& p) {
  const double span = p.max - p.min;
  return span <= 2.0 ? 3 : span <= 50.0 ? 2 : 1;
}

}  // namespace

SettingsDialog::SettingsDialog(const core::DetectorOptions& detector,
                               const core::StabilityOptions& stability, QWidget* parent)
    : QDialog(parent), detector_(detector), stability_(stability) {
  setWindowTitle(tr("Settings"));
  auto* layout = new QVBoxLayout(this);
  tabs_ = new QTabWidget(this);
  layout->addWidget(tabs_);

  std::string current_group;
  QFormLayout* form = nullptr;
  for (const core::ParameterInfo& p : core::parameterTable()) {
    if (p.group() != current_group) {
      current_group = std::string(p.group());
      auto* page = new QWidget;
      form = new QFormLayout(page);
      auto* scroll = new QScrollArea;
      scroll->setWidget(page);
      scroll->setWidgetResizable(true);
      tabs_->addTab(scroll, groupTitle(current_group));
    }
    const core::DetectorOptions defaults;
    const QString tip = tr("%1\nKey: %2\nDefault: %3%4\nRange: %5 to %6")
                            .arg(parameterDescription(p), QString::fromStdString(p.key))
                            .arg(p.get(defaults))
                            .arg(unitSuffix(p.unit))
                            .arg(p.min)
                            .arg(p.max);
    auto* label = new QLabel(parameterDescription(p));
    label->setWordWrap(true);
    label->setToolTip(tip);
    const core::ParameterInfo* info = &p;
    if (p.type == core::ParameterInfo::Type::Boolean) {
      auto* box = new QCheckBox;
      box->setToolTip(tip);
      box->setObjectName(QString::fromStdString(p.key));
      form->addRow(label, box);
      loaders_.push_back([this, box, info] { box->setChecked(info->get(detector_) != 0.0); });
      connect(box, &QCheckBox::toggled, this, [this, info](bool on) {
        if (loading_) return;
        info->set(detector_, on ? 1.0 : 0.0);
        emit detectorOptionsChanged(detector_);
      });
    } else {
      auto* spin = new QDoubleSpinBox;
      spin->setObjectName(QString::fromStdString(p.key));
      spin->setRange(p.min, p.max);
      spin->setDecimals(p.type == core::ParameterInfo::Type::Integer ? 0 : decimalsFor(p));
      spin->setSingleStep(p.type == core::ParameterInfo::Type::Integer ? 1.0
                                                                       : (p.max - p.min) / 100.0);
      spin->setSuffix(unitSuffix(p.unit));
      spin->setToolTip(tip);
      spin->setKeyboardTracking(false);
      form->addRow(label, spin);
      loaders_.push_back([this, spin, info] { spin->setValue(info->get(detector_)); });
      connect(spin, &QDoubleSpinBox::valueChanged, this, [this, spin, info](double v) {
        if (loading_) return;
        core::DetectorOptions next = detector_;
        info->set(next, v);
        try {
          next.check();
        } catch (const core::Error& e) {
          spin->setStyleSheet(QStringLiteral("QDoubleSpinBox { background: #5a2a00; }"));
          spin->setToolTip(QString::fromStdString(e.what()));
          return;
        }
        spin->setStyleSheet(QString());
        detector_ = next;
        emit detectorOptionsChanged(detector_);
      });
    }
  }

  // Patient guidance (stability).
  {
    auto* page = new QWidget;
    auto* f = new QFormLayout(page);
    struct Row {
      QString label;
      double min, max, step;
      QString suffix;
      double core::StabilityOptions::*real;
    };
    const Row rows[] = {
        {tr("Largest movement that still counts as still"), 0.5, 100, 0.5, tr(" px"),
         &core::StabilityOptions::tolerance_px},
        {tr("The same for 3D joints (stereo)"), 0.5, 100, 0.5, tr(" mm"),
         &core::StabilityOptions::tolerance_mm},
        {tr("How long the hand must be held still"), 0, 60, 0.5, tr(" s"),
         &core::StabilityOptions::hold_time_s},
    };
    for (const Row& row : rows) {
      auto* spin = new QDoubleSpinBox;
      spin->setRange(row.min, row.max);
      spin->setSingleStep(row.step);
      spin->setSuffix(row.suffix);
      spin->setKeyboardTracking(false);
      f->addRow(row.label, spin);
      const auto member = row.real;
      loaders_.push_back([this, spin, member] { spin->setValue(stability_.*member); });
      connect(spin, &QDoubleSpinBox::valueChanged, this, [this, member](double v) {
        if (loading_) return;
        stability_.*member = v;
        emit stabilityOptionsChanged(stability_);
      });
    }
    auto* frames = new QSpinBox;
    frames->setRange(1, 1000);
    f->addRow(tr("Consecutive detections needed"), frames);
    loaders_.push_back([this, frames] { frames->setValue(stability_.min_frames); });
    connect(frames, &QSpinBox::valueChanged, this, [this](int v) {
      if (loading_) return;
      stability_.min_frames = v;
      emit stabilityOptionsChanged(stability_);
    });
    tabs_->addTab(page, tr("Patient guidance"));
  }

  auto* buttons =
      new QDialogButtonBox(QDialogButtonBox::Close | QDialogButtonBox::RestoreDefaults, this);
  connect(buttons->button(QDialogButtonBox::RestoreDefaults), &QPushButton::clicked, this,
          &SettingsDialog::restoreDefaults);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::accept);
  layout->addWidget(buttons);
  load();
  resize(620, 560);
}

void SettingsDialog::load() {
  loading_ = true;
  for (auto& l : loaders_) l();
  loading_ = false;
}

void SettingsDialog::restoreDefaults() {
  const bool verify = detector_.verification.enabled;
  detector_ = core::DetectorOptions{};
  detector_.verification.enabled = verify || detector_.verification.enabled;
  const auto expected = stability_.expected_hand;
  const auto area = stability_.working_area;
  stability_ = core::StabilityOptions{};
  stability_.expected_hand = expected;  // the scan's hand and area are not preferences
  stability_.working_area = area;
  load();
  emit detectorOptionsChanged(detector_);
  emit stabilityOptionsChanged(stability_);
}

}  // namespace fj::ui
