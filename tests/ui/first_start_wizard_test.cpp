// The first-start wizard: no camera gives a clear message and the demo; the source starts; the
// third page follows what the detector sees.
#include <QtTest>

#include "strict_main.h"

#include <QLabel>
#include <QRadioButton>

#include "first_start_wizard.h"
#include "main_window.h"

using namespace fj;

class FirstStartWizardTest : public QObject {
  Q_OBJECT
 private slots:
  void walksThroughTheFirstHour() {
    ui::MainWindow window;
    ui::FirstStartWizard wizard(window);
    wizard.show();
    const bool cameras = !ui::FirstStartWizard::cameraDevices().isEmpty();
    auto radios = wizard.findChildren<QRadioButton*>();
    QCOMPARE(radios.size(), 2);
    if (!cameras) {
      QVERIFY(radios[0]->isChecked());  // the demo
      QVERIFY(!radios[1]->isEnabled());
      bool said = false;
      for (QLabel* l : wizard.findChildren<QLabel*>())
        said = said || l->text().contains(QStringLiteral("No camera was found"));
      QVERIFY(said);
    }
    radios[0]->setChecked(true);
    wizard.next();  // starts the demo
    QTRY_VERIFY_WITH_TIMEOUT(!window.liveView()->image().isNull(), 20000);
    wizard.next();
    QCOMPARE(wizard.currentId(), 2);
    QLabel* status = nullptr;
    for (QLabel* l : wizard.currentPage()->findChildren<QLabel*>())
      if (l->text().startsWith(QStringLiteral("Waiting"))) status = l;
    QVERIFY(status);
    QTRY_VERIFY_WITH_TIMEOUT(!status->text().startsWith(QStringLiteral("Waiting")), 20000);
    QVERIFY(!wizard.grab().isNull());
    window.controller().stopSource();
  }
};

FJ_QTEST_MAIN(FirstStartWizardTest)
#include "first_start_wizard_test.moc"
