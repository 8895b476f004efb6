#include "settings_dialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QScrollArea>
#include <QSettings>
#include <QSpinBox>
#include <QTabWidget>
#include <QVBoxLayout>
#include <cmath>

#include "detector/errors.h"
#include "language.h"
#include "settings_keys.h"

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
  return QStringLiteral(" ") + QCoreApplication::translate("DetectorUnits", unit.c_str());
}

QString languageName(const QString& code) {
  for (const LanguageInfo& l : availableLanguages())
    if (l.code == code) return l.name;
  return code;
}

int decimalsFor(const core::ParameterInfo& p) {
  const double span = p.max - p.min;
  return span <= 2.0 ? 3 : span <= 50.0 ? 2 : 1;
}

}  // namespace

SettingsDialog::SettingsDialog(const core::DetectorOptions& detector,
                               const core::StabilityOptions& stability, QWidget* parent)
    : QDialog(parent), detector_(detector), stability_(stability) {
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
      tabs_->addTab(scroll, QString());
      retranslators_.push_back([this, scroll, g = current_group] {
        tabs_->setTabText(tabs_->indexOf(scroll), groupTitle(g));
      });
    }
    auto* label = new QLabel;
    label->setWordWrap(true);
    const core::ParameterInfo* info = &p;
    const auto tip = [info] {
      const core::DetectorOptions defaults;
      return tr("%1\nKey: %2\nDefault: %3%4\nRange: %5 to %6")
          .arg(parameterDescription(*info), QString::fromStdString(info->key))
          .arg(info->get(defaults))
          .arg(unitSuffix(info->unit))
          .arg(info->min)
          .arg(info->max);
    };
    if (p.type == core::ParameterInfo::Type::Boolean) {
      auto* box = new QCheckBox;
      retranslators_.push_back([label, box, tip, info] {
        label->setText(parameterDescription(*info));
        label->setToolTip(tip());
        box->setToolTip(tip());
      });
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
      retranslators_.push_back([label, spin, tip, info] {
        label->setText(parameterDescription(*info));
        label->setToolTip(tip());
        spin->setToolTip(tip());
        spin->setSuffix(unitSuffix(info->unit));
      });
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
      const char* label;
      double min, max, step;
      const char* suffix;
      double core::StabilityOptions::*real;
    };
    const Row rows[] = {
        {QT_TR_NOOP("Largest movement that still counts as still"), 0.5, 100, 0.5,
         QT_TR_NOOP(" px"), &core::StabilityOptions::tolerance_px},
        {QT_TR_NOOP("The same for 3D joints (stereo)"), 0.5, 100, 0.5, QT_TR_NOOP(" mm"),
         &core::StabilityOptions::tolerance_mm},
        {QT_TR_NOOP("How long the hand must be held still"), 0, 60, 0.5, QT_TR_NOOP(" s"),
         &core::StabilityOptions::hold_time_s},
    };
    for (const Row& row : rows) {
      auto* spin = new QDoubleSpinBox;
      spin->setRange(row.min, row.max);
      spin->setSingleStep(row.step);
      spin->setKeyboardTracking(false);
      f->addRow(new QLabel, spin);
      retranslators_.push_back([f, spin, row] {
        spin->setSuffix(tr(row.suffix));
        if (auto* l = qobject_cast<QLabel*>(f->labelForField(spin))) l->setText(tr(row.label));
      });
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
    f->addRow(new QLabel, frames);
    loaders_.push_back([this, frames] { frames->setValue(stability_.min_frames); });
    connect(frames, &QSpinBox::valueChanged, this, [this](int v) {
      if (loading_) return;
      stability_.min_frames = v;
      emit stabilityOptionsChanged(stability_);
    });
    tabs_->addTab(page, QString());
    retranslators_.push_back([this, f, frames, page] {
      tabs_->setTabText(tabs_->indexOf(page), tr("Patient guidance"));
      if (auto* l = qobject_cast<QLabel*>(f->labelForField(frames)))
        l->setText(tr("Consecutive detections needed"));
    });
  }

  // Languages: the operator's (this window and the main window) and the patient's.
  {
    auto* page = new QWidget;
    auto* f = new QFormLayout(page);
    QSettings st;
    const auto combo = [&](const char* key, const QString& object_name) {
      auto* box = new QComboBox;
      box->setObjectName(object_name);
      box->addItem(QString(), QString());  // the "system" / "same as" entry, named in retranslate
      for (const LanguageInfo& l : availableLanguages()) box->addItem(l.name, l.code);
      box->setCurrentIndex(std::max(0, box->findData(st.value(QLatin1String(key)).toString())));
      return box;
    };
    operator_language_ = combo(keys::kLanguage, QStringLiteral("operator_language"));
    patient_language_ = combo(keys::kPatientLanguage, QStringLiteral("patient_language"));
    f->addRow(new QLabel, operator_language_);
    f->addRow(new QLabel, patient_language_);
    connect(operator_language_, &QComboBox::activated, this, [this] {
      const QString code = operator_language_->currentData().toString();
      QSettings().setValue(keys::kLanguage, code);
      emit operatorLanguageChanged(code);
    });
    connect(patient_language_, &QComboBox::activated, this, [this] {
      const QString code = patient_language_->currentData().toString();
      QSettings().setValue(keys::kPatientLanguage, code);
      emit patientLanguageChanged(code);
    });
    retranslators_.push_back([this, f, page] {
      tabs_->setTabText(tabs_->indexOf(page), tr("Language"));
      operator_language_->setItemText(
          0, tr("As the system (%1)").arg(languageName(resolveLanguage(QString()))));
      patient_language_->setItemText(0, tr("As the operator window"));
      if (auto* l = qobject_cast<QLabel*>(f->labelForField(operator_language_)))
        l->setText(tr("Operator windows:"));
      if (auto* l = qobject_cast<QLabel*>(f->labelForField(patient_language_)))
        l->setText(tr("Patient window:"));
    });
    tabs_->addTab(page, QString());
  }

  auto* buttons =
      new QDialogButtonBox(QDialogButtonBox::Close | QDialogButtonBox::RestoreDefaults, this);
  connect(buttons->button(QDialogButtonBox::RestoreDefaults), &QPushButton::clicked, this,
          &SettingsDialog::restoreDefaults);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::accept);
  layout->addWidget(buttons);
  load();
  retranslate();
  resize(620, 560);
}

void SettingsDialog::retranslate() {
  setWindowTitle(tr("Settings"));
  for (auto& r : retranslators_) r();
}

void SettingsDialog::changeEvent(QEvent* e) {
  if (e->type() == QEvent::LanguageChange) retranslate();
  QDialog::changeEvent(e);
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
