// The settings dialog is generated from the parameter table and applies changes live.
#include <QtTest>

#include "strict_main.h"

#include <QDoubleSpinBox>
#include <QTabWidget>

#include "settings_dialog.h"

using namespace fj;

class SettingsDialogTest : public QObject {
  Q_OBJECT
 private slots:
  void editsApplyAndDefaultsRestore() {
    ui::SettingsDialog d(core::DetectorOptions{}, core::StabilityOptions{});
    QVERIFY(d.tabs()->count() >= 6);  // five detector stages and patient guidance
    auto* spin = d.findChild<QDoubleSpinBox*>(QStringLiteral("segmentation.ratio_threshold"));
    QVERIFY(spin);
    QCOMPARE(spin->value(), core::DetectorOptions{}.segmentation.ratio_threshold);
    QSignalSpy spy(&d, &ui::SettingsDialog::detectorOptionsChanged);
    spin->setValue(1.5);
    QCOMPARE(spy.count(), 1);
    QCOMPARE(d.detectorOptions().segmentation.ratio_threshold, 1.5);
    d.restoreDefaults();
    QCOMPARE(d.detectorOptions().segmentation.ratio_threshold,
             core::DetectorOptions{}.segmentation.ratio_threshold);
    QCOMPARE(spin->value(), core::DetectorOptions{}.segmentation.ratio_threshold);
  }

  void everyParameterHasAnEditorWithItsRange() {
    ui::SettingsDialog d(core::DetectorOptions{}, core::StabilityOptions{});
    for (const auto& p : core::parameterTable()) {
      QWidget* w = d.findChild<QWidget*>(QString::fromStdString(p.key));
      QVERIFY2(w, p.key.c_str());
      if (auto* spin = qobject_cast<QDoubleSpinBox*>(w)) {
        QCOMPARE(spin->minimum(), p.min);
        QCOMPARE(spin->maximum(), p.max);
      }
    }
  }
};

FJ_QTEST_MAIN(SettingsDialogTest)
#include "settings_dialog_test.moc"
