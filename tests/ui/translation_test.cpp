// Translations: every message the patient window can show has a Danish translation, so do the
// rejection reasons and the detector parameters; switching the patient's or the operator's
// language at run time changes the visible texts, each independently of the other.
#include <QtTest>

#include "strict_main.h"

#include <QComboBox>
#include <QMenuBar>
#include <QSettings>
#include <QTabWidget>
#include <set>
#include <string>

#include "detector/detector_options.h"
#include "language.h"
#include "live_view.h"
#include "main_window.h"
#include "patient_window.h"
#include "settings_dialog.h"
#include "settings_keys.h"

using namespace fj;

namespace {

// Every guidance state, enumerated through the core's own names (toString names each state once;
// past the last one it falls back to a name already seen).
std::vector<core::GuidanceState> allStates() {
  std::vector<core::GuidanceState> states;
  std::set<std::string> seen;
  for (int i = 0;; ++i) {
    const auto s = static_cast<core::GuidanceState>(i);
    if (!seen.insert(std::string(core::toString(s))).second) break;
    states.push_back(s);
  }
  return states;
}

// Every rejection reason the detector can report (toString says "unknown" past the last one).
std::vector<core::Reason> allReasons() {
  std::vector<core::Reason> reasons;
  for (int i = 0; core::toString(static_cast<core::Reason>(i)) != "unknown"; ++i)
    reasons.push_back(static_cast<core::Reason>(i));
  return reasons;
}

// A text that is a sentence (not a code, number or abbreviation) must read differently translated.
bool isSentence(const QString& s) {
  return s.count(QLatin1Char(' ')) >= 1;
}

// Every message the patient window can show in `language` (null: the application's language):
// all guidance states, with every single rejection reason, each expected hand and count-downs.
std::vector<QString> allPatientMessages(const ui::PatientLanguage* language) {
  std::vector<std::vector<core::Reason>> reason_sets{{}};
  for (core::Reason r : allReasons()) reason_sets.push_back({r});
  const std::optional<core::Handedness> hands[] = {std::nullopt, core::Handedness::Left,
                                                   core::Handedness::Right};
  const std::pair<double, double> holds[] = {{2.0, 0.0}, {1.0, 0.5}, {5.0, 0.0}};  // hold, held
  std::vector<QString> messages;
  for (core::GuidanceState state : allStates())
    for (const auto& reasons : reason_sets)
      for (const auto& hand : hands)
        for (const auto& [hold, held] : holds) {
          core::StabilityUpdate u;
          u.state = state;
          u.reasons = reasons;
          u.held_s = held;
          messages.push_back(ui::guidanceMessage(u, hand, hold, language));
        }
  return messages;
}

QMenu* firstMenu(QMainWindow& w) {
  const auto actions = w.menuBar()->actions();
  return actions.isEmpty() ? nullptr : actions.first()->menu();
}

}  // namespace

class TranslationTest : public QObject {
  Q_OBJECT
 private slots:
  void init() { ui::setApplicationLanguage(QStringLiteral("en")); }
  void cleanupTestCase() { ui::setApplicationLanguage(QStringLiteral("en")); }

  void translationsAreEmbedded() {
    QVERIFY(QFile::exists(QStringLiteral(":/i18n/fingerjoint_da.qm")));
    QVERIFY(QFile::exists(QStringLiteral(":/i18n/fingerjoint_de.qm")));
    QStringList codes;
    for (const auto& l : ui::availableLanguages()) codes << l.code;
    QCOMPARE(codes, QStringList({"en", "da", "de"}));
    QCOMPARE(ui::resolveLanguage(QStringLiteral("da_DK")), QStringLiteral("da"));
    QCOMPARE(ui::resolveLanguage(QStringLiteral("de-AT")), QStringLiteral("de"));
    QCOMPARE(ui::resolveLanguage(QStringLiteral("en_GB")), QStringLiteral("en"));
  }

  // Run by ctest a second time with LANG=da_DK.UTF-8: the default follows the system locale.
  void defaultFollowsTheSystemLocale() {
    const QByteArray expected = qgetenv("FJ_EXPECT_SYSTEM_LANGUAGE");
    if (expected.isEmpty()) QSKIP("FJ_EXPECT_SYSTEM_LANGUAGE not set (the LANG=da_DK run sets it)");
    QCOMPARE(ui::resolveLanguage(QString()), QString::fromLatin1(expected));
    QCOMPARE(ui::setApplicationLanguage(QString()), QString::fromLatin1(expected));
  }

  void everyPatientMessageHasADanishTranslation() {
    ui::PatientLanguage danish, german;
    QVERIFY(danish.setLanguage(QStringLiteral("da")));
    QVERIFY(german.setLanguage(QStringLiteral("de")));
    QCOMPARE(allStates().size(), std::size_t(7));
    const auto en = allPatientMessages(nullptr);
    const auto da = allPatientMessages(&danish);
    const auto de = allPatientMessages(&german);
    QCOMPARE(da.size(), en.size());
    for (std::size_t i = 0; i < en.size(); ++i) {
      QVERIFY(!en[i].isEmpty());
      QVERIFY2(!da[i].isEmpty(), qPrintable(en[i]));
      QVERIFY2(!da[i].contains(QLatin1String("%n")), qPrintable(da[i]));
      if (isSentence(en[i])) {
        QVERIFY2(da[i] != en[i], qPrintable(QStringLiteral("untranslated (da): ") + en[i]));
        QVERIFY2(de[i] != en[i], qPrintable(QStringLiteral("untranslated (de): ") + en[i]));
      }
    }
    QVERIFY(std::set<QString>(en.begin(), en.end()).size() >= 12);  // every distinct sentence

    // The window's own texts too.
    ui::PatientWindow w;
    const QString title = w.windowTitle();
    w.setLanguage(QStringLiteral("da"));
    QVERIFY(w.windowTitle() != title);
    QCOMPARE(w.windowTitle(), QStringLiteral("FingerJoint — patientvisning"));
  }

  void rejectionReasonsAndParametersAreTranslated() {
    std::vector<QString> english;
    for (core::Reason r : allReasons()) english.push_back(ui::reasonText(r));
    std::vector<QString> descriptions;
    for (const auto& p : core::parameterTable()) {
      QCOMPARE(ui::parameterDescription(p), QString::fromStdString(p.description));
      descriptions.push_back(ui::parameterDescription(p));
    }
    QCOMPARE(ui::setApplicationLanguage(QStringLiteral("da")), QStringLiteral("da"));
    const auto reasons = allReasons();
    for (std::size_t i = 0; i < reasons.size(); ++i) {
      const QString da = ui::reasonText(reasons[i]);
      QVERIFY2(!da.isEmpty() && da != english[i], qPrintable(english[i]));
    }
    const auto table = core::parameterTable();
    for (std::size_t i = 0; i < table.size(); ++i)
      QVERIFY2(
          ui::parameterDescription(table[i]) != descriptions[i],
          qPrintable(QStringLiteral("no Danish text (list it in detector_option_strings.cpp): ") +
                     descriptions[i]));
  }

  // Long sentences (German especially) shrink the font only as far as needed, and always fit.
  void everyPatientMessageFitsTheWindow() {
    ui::PatientLanguage languages[3];
    languages[1].setLanguage(QStringLiteral("da"));
    languages[2].setLanguage(QStringLiteral("de"));
    ui::PatientWindow w;
    for (const QSize size : {QSize(480, 360), QSize(720, 720), QSize(1280, 800), QSize(1920, 1080)})
      for (const auto& language : languages)
        for (const QString& m : allPatientMessages(&language)) {
          const QFont f = ui::patientMessageFont(w.font(), m, size);
          QVERIFY2(f.pixelSize() > ui::kSmallestMessagePx, qPrintable(m));
        }
    // FJ_SCREENSHOT_DIR set: the longest message of each language in a 720 x 720 window, to look
    // at.
    const QString shots = qEnvironmentVariable("FJ_SCREENSHOT_DIR");
    if (!shots.isEmpty()) {
      const char* codes[] = {"en", "da", "de"};
      w.resize(720, 720);
      QImage frame(320, 240, QImage::Format_RGB888);
      frame.fill(Qt::darkGray);
      for (int l = 0; l < 3; ++l) {
        w.setLanguage(QString::fromLatin1(codes[l]));
        core::StabilityUpdate longest;
        for (core::GuidanceState state : allStates()) {
          core::StabilityUpdate u;
          u.state = state;
          u.reasons = {core::Reason::FingersCross};
          w.setFrame(frame, u);
          const QString m = w.message();
          w.setFrame(frame, longest);
          if (m.size() > w.message().size()) longest = u;
        }
        w.setFrame(frame, longest);
        QVERIFY(w.grab().save(QStringLiteral("%1/patient_longest_%2.png").arg(shots, codes[l])));
      }
    }
    // Short messages keep the full size (a third of the message box).
    const QSize size(800, 600);
    const QFont f = ui::patientMessageFont(w.font(), QStringLiteral("Hold still"), size);
    QCOMPARE(f.pixelSize(), int(ui::patientMessageBox(size).height()) / 3);
  }

  void switchingThePatientLanguageChangesTheVisibleText() {
    ui::PatientWindow w;
    w.resize(800, 600);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.setExpectedHand(core::Handedness::Right);
    QImage frame(320, 240, QImage::Format_RGB888);
    frame.fill(Qt::darkGray);
    core::StabilityUpdate u;
    u.state = core::GuidanceState::NoHand;
    w.setFrame(frame, u);
    QCOMPARE(w.message(), QStringLiteral("Place your right hand inside the frame"));
    const QImage english = w.grab().toImage();

    w.setLanguage(QStringLiteral("da"));
    QCOMPARE(w.message(), QStringLiteral("Læg din højre hånd inden for rammen"));
    const QImage danish = w.grab().toImage();
    QVERIFY(danish != english);  // the painted text changed
    QCOMPARE(w.accessibleDescription(), w.message());

    w.setLanguage(QStringLiteral("de"));
    QCOMPARE(w.message(), QStringLiteral("Bitte legen Sie Ihre rechte Hand in den Rahmen"));

    // The patient's own language does not follow the operator's...
    w.setLanguage(QStringLiteral("da"));
    ui::setApplicationLanguage(QStringLiteral("de"));
    QCoreApplication::processEvents();
    QCOMPARE(w.message(), QStringLiteral("Læg din højre hånd inden for rammen"));
    // ...unless it is set to follow it.
    w.setLanguage(QString());
    QCOMPARE(w.message(), QStringLiteral("Bitte legen Sie Ihre rechte Hand in den Rahmen"));
    ui::setApplicationLanguage(QStringLiteral("en"));
    QCoreApplication::processEvents();
    QTRY_COMPARE(w.message(), QStringLiteral("Place your right hand inside the frame"));
  }

  void switchingTheOperatorLanguageRetranslatesTheMainWindow() {
    ui::MainWindow w;
    w.show();
    QMenu* file = firstMenu(w);
    QVERIFY(file);
    QCOMPARE(file->title(), QStringLiteral("&File"));
    ui::setApplicationLanguage(QStringLiteral("da"));
    QTRY_COMPARE(file->title(), QStringLiteral("&Filer"));
    QCOMPARE(w.patientWindow()->message(), QStringLiteral("Læg din hånd inden for rammen"));
    ui::setApplicationLanguage(QStringLiteral("de"));
    QTRY_COMPARE(file->title(), QStringLiteral("&Datei"));
    ui::setApplicationLanguage(QStringLiteral("en"));
    QTRY_COMPARE(file->title(), QStringLiteral("&File"));
    w.close();
  }

  void settingsDialogSwitchesAndStoresBothLanguages() {
    QSettings().remove(QLatin1String(ui::keys::kLanguage));
    QSettings().remove(QLatin1String(ui::keys::kPatientLanguage));
    ui::SettingsDialog d(core::DetectorOptions{}, core::StabilityOptions{});
    d.show();
    auto* op = d.findChild<QComboBox*>(QStringLiteral("operator_language"));
    auto* patient = d.findChild<QComboBox*>(QStringLiteral("patient_language"));
    QVERIFY(op && patient);
    QCOMPARE(op->count(), 4);  // the system's, English, Danish, German
    QSignalSpy op_spy(&d, &ui::SettingsDialog::operatorLanguageChanged);
    QSignalSpy patient_spy(&d, &ui::SettingsDialog::patientLanguageChanged);

    patient->setCurrentIndex(patient->findData(QStringLiteral("de")));
    emit patient->activated(patient->currentIndex());
    QCOMPARE(patient_spy.count(), 1);
    QCOMPARE(patient_spy.first().first().toString(), QStringLiteral("de"));
    QCOMPARE(QSettings().value(QLatin1String(ui::keys::kPatientLanguage)).toString(),
             QStringLiteral("de"));

    const int language_tab = d.tabs()->count() - 1;
    QCOMPARE(d.tabs()->tabText(language_tab), QStringLiteral("Language"));
    op->setCurrentIndex(op->findData(QStringLiteral("da")));
    emit op->activated(op->currentIndex());
    QCOMPARE(op_spy.count(), 1);
    QCOMPARE(QSettings().value(QLatin1String(ui::keys::kLanguage)).toString(),
             QStringLiteral("da"));
    ui::setApplicationLanguage(op_spy.first().first().toString());
    QTRY_COMPARE(d.tabs()->tabText(language_tab), QStringLiteral("Sprog"));  // retranslated
    QCOMPARE(d.windowTitle(), QStringLiteral("Indstillinger"));
    QCOMPARE(d.tabs()->tabText(0), QStringLiteral("Segmentering"));
    if (const QString shots = qEnvironmentVariable("FJ_SCREENSHOT_DIR"); !shots.isEmpty()) {
      d.tabs()->setCurrentIndex(language_tab);
      QCoreApplication::processEvents();  // the layout follows the longer texts
      QVERIFY(d.grab().save(shots + QStringLiteral("/settings_language_da.png")));
      d.tabs()->setCurrentIndex(0);
      QVERIFY(d.grab().save(shots + QStringLiteral("/settings_segmentation_da.png")));
    }
    QSettings().remove(QLatin1String(ui::keys::kLanguage));
    QSettings().remove(QLatin1String(ui::keys::kPatientLanguage));
  }
};

FJ_QTEST_MAIN(TranslationTest)
#include "translation_test.moc"
