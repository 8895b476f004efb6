#include "gui_startup.h"

#include <sys/socket.h>
#include <unistd.h>
#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>
#include <QImage>
#include <QImageWriter>
#include <QSaveFile>
#include <QSettings>
#include <QSocketNotifier>
#include <QTimer>
#include <csignal>
#include <cstdio>

#include "first_start_wizard.h"
#include "language.h"
#include "main_window.h"
#include "patient_window.h"
#include "settings_keys.h"

namespace fj::ui {
namespace {

int g_signal_fd[2] = {-1, -1};

void onSignal(int) {
  const char c = 1;
  [[maybe_unused]] const auto n = ::write(g_signal_fd[0], &c, 1);
}

// Why `path` cannot take a screenshot, or an empty string. Checked before the run starts and again
// when it is written, so that a mistyped path (a calibration, a labels file) is never touched.
QString screenshotProblem(const QString& path) {
  const QFileInfo info(path);
  const QByteArray format = info.suffix().toLower().toLatin1();
  if (format.isEmpty() || !QImageWriter::supportedImageFormats().contains(format))
    return QStringLiteral("not an image file name (use .png)");
  if (info.exists() && !info.isFile()) return QStringLiteral("is not a regular file");
  if (!info.absoluteDir().exists()) return QStringLiteral("no such folder");
  return {};
}

// Writes the image beside `path` and renames it over it: an existing file is replaced whole or
// not at all.
bool saveScreenshot(const QImage& image, const QString& path) {
  const QString problem = screenshotProblem(path);
  if (problem.isEmpty()) {
    QSaveFile file(path);
    const QByteArray format = QFileInfo(path).suffix().toLower().toLatin1();
    if (file.open(QIODevice::WriteOnly) && image.save(&file, format.constData()) && file.commit())
      return true;
    std::fprintf(stderr, "fingerjoint: cannot write %s: %s\n", qPrintable(path),
                 qPrintable(file.errorString()));
    return false;
  }
  std::fprintf(stderr, "fingerjoint: cannot write %s: %s\n", qPrintable(path),
               qPrintable(problem));
  return false;
}

bool saveScreenshots(MainWindow& window, const StartupOptions& o) {
  bool ok = true;
  if (!o.screenshot.isEmpty()) ok = saveScreenshot(window.grab().toImage(), o.screenshot) && ok;
  if (!o.patient_screenshot.isEmpty())
    ok = saveScreenshot(window.patientWindow()->grab().toImage(), o.patient_screenshot) && ok;
  return ok;
}

}  // namespace

void initialiseApplication(QApplication& app) {
  QApplication::setApplicationName(QStringLiteral("FingerJoint"));
  QApplication::setOrganizationName(QStringLiteral("FingerJoint"));
  QApplication::setApplicationVersion(QStringLiteral(FJ_VERSION));
  QApplication::setApplicationDisplayName(QStringLiteral("FingerJoint"));
  QSettings::setDefaultFormat(QSettings::IniFormat);
  app.setQuitOnLastWindowClosed(true);
}

StartupOptions parseCommandLine(QApplication& app, QCommandLineParser& parser) {
  parser.setApplicationDescription(
      QApplication::translate("main",
                              "Finger joint detection and patient guidance for autonomous "
                              "rheumatoid-arthritis ultrasound scans."));
  parser.addHelpOption();
  parser.addVersionOption();
  const QCommandLineOption demo(
      QStringLiteral("demo"),
      QApplication::translate("main", "Start with the built-in demo source (a synthetic hand)."));
  const QCommandLineOption camera(
      QStringLiteral("camera"),
      QApplication::translate("main", "Start with a camera (index or device path)."),
      QStringLiteral("device"));
  const QCommandLineOption video(QStringLiteral("video"),
                                 QApplication::translate("main", "Start with a video file."),
                                 QStringLiteral("file"));
  const QCommandLineOption images(
      QStringLiteral("images"),
      QApplication::translate("main", "Start by replaying a folder of images."),
      QStringLiteral("folder"));
  const QCommandLineOption fps(
      QStringLiteral("fps"),
      QApplication::translate("main", "Replay rate for --images (default 5)."),
      QStringLiteral("rate"), QStringLiteral("5"));
  const QCommandLineOption quit(QStringLiteral("quit-after"),
                                QApplication::translate("main", "Quit after this many seconds."),
                                QStringLiteral("seconds"));
  const QCommandLineOption shot(
      QStringLiteral("screenshot"),
      QApplication::translate("main",
                              "Save the operator window as PNG when quitting (with --quit-after)."),
      QStringLiteral("file"));
  const QCommandLineOption pshot(
      QStringLiteral("patient-screenshot"),
      QApplication::translate("main",
                              "Save the patient window as PNG when quitting (with --quit-after)."),
      QStringLiteral("file"));
  const QCommandLineOption patient(QStringLiteral("patient"),
                                   QApplication::translate("main", "Show the patient window."));
  const QCommandLineOption full(
      QStringLiteral("patient-full-screen"),
      QApplication::translate("main", "Show the patient window full screen."));
  const QCommandLineOption lang(
      QStringLiteral("language"),
      QApplication::translate("main", "User interface language (e.g. da, de, en)."),
      QStringLiteral("code"));
  parser.addOptions({demo, camera, video, images, fps, quit, shot, pshot, patient, full, lang});
  parser.process(app);
  StartupOptions o;
  o.demo = parser.isSet(demo);
  o.camera = parser.value(camera);
  o.video = parser.value(video);
  o.images = parser.value(images);
  bool ok = true;
  o.fps = parser.value(fps).toDouble(&ok);
  if (!ok || o.fps <= 0 || o.fps > 240) {
    std::fprintf(stderr, "fingerjoint: --fps must be a rate between 0 and 240\n");
    std::exit(2);
  }
  if (parser.isSet(quit)) {
    o.quit_after_s = parser.value(quit).toDouble(&ok);
    if (!ok || !(o.quit_after_s > 0 && o.quit_after_s <= 7 * 24 * 3600)) {
      std::fprintf(stderr, "fingerjoint: --quit-after must be a positive number of seconds\n");
      std::exit(2);
    }
  }
  o.screenshot = parser.value(shot);
  o.patient_screenshot = parser.value(pshot);
  for (const QString& path : {o.screenshot, o.patient_screenshot}) {
    const QString problem = path.isEmpty() ? QString() : screenshotProblem(path);
    if (!problem.isEmpty()) {
      std::fprintf(stderr, "fingerjoint: cannot write %s: %s\n", qPrintable(path),
                   qPrintable(problem));
      std::exit(2);
    }
  }
  o.show_patient = parser.isSet(patient) || parser.isSet(full) || !o.patient_screenshot.isEmpty();
  o.patient_full_screen = parser.isSet(full);
  o.language = parser.value(lang);
  if (!o.language.isEmpty()) {
    QStringList codes;
    for (const LanguageInfo& l : availableLanguages()) codes << l.code;
    if (!codes.contains(o.language)) {
      std::fprintf(stderr, "fingerjoint: --language %s: no such translation (%s)\n",
                   qPrintable(o.language), qPrintable(codes.join(QStringLiteral(", "))));
      std::exit(2);
    }
  }
  if (!parser.positionalArguments().isEmpty()) {
    std::fprintf(stderr, "fingerjoint: unexpected argument %s (see --help)\n",
                 qPrintable(parser.positionalArguments().first()));
    std::exit(2);
  }
  return o;
}

void installTranslators(QApplication&, const QString& language) {
  // --language wins over the stored choice for this run only; neither set: the system locale.
  setApplicationLanguage(!language.isEmpty() ? language
                                             : QSettings().value(keys::kLanguage).toString());
}

void runStartup(MainWindow& window, const StartupOptions& o) {
  if (::socketpair(AF_UNIX, SOCK_STREAM, 0, g_signal_fd) == 0) {
    auto* notifier = new QSocketNotifier(g_signal_fd[1], QSocketNotifier::Read, &window);
    QObject::connect(notifier, &QSocketNotifier::activated, &window, [&window] {
      char c;
      [[maybe_unused]] const auto n = ::read(g_signal_fd[1], &c, 1);
      // SIGTERM ends cleanly, without questions: exit(), not quit(), which in Qt 6 closes the
      // windows first and so would ask about unsaved joint sets.
      window.endWithoutQuestions();
      QApplication::exit(0);
    });
    struct sigaction sa {};
    sa.sa_handler = onSignal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESTART;
    sigaction(SIGTERM, &sa, nullptr);
    sigaction(SIGINT, &sa, nullptr);
  }
  window.show();
  if (o.demo)
    window.startDemo();
  else if (!o.camera.isEmpty())
    window.controller().startSource(
        [d = o.camera.toStdString()] {
          return core::makeCameraSource({d, 0, 0, 0});
        },
        QStringLiteral("camera"));
  else if (!o.video.isEmpty())
    window.controller().startSource(
        [f = o.video.toStdString()] { return core::makeVideoFileSource(f, true); },
        QStringLiteral("video"));
  else if (!o.images.isEmpty())
    window.startFolderPath(o.images, o.fps);
  const bool source_given =
      o.demo || !o.camera.isEmpty() || !o.video.isEmpty() || !o.images.isEmpty();
  QSettings settings;
  if (!source_given && o.quit_after_s <= 0 &&
      !settings.value(keys::kFirstRunDone, false).toBool()) {
    settings.setValue(keys::kFirstRunDone, true);
    QTimer::singleShot(0, &window, [&window] {
      auto* wizard = new FirstStartWizard(window, &window);
      wizard->setAttribute(Qt::WA_DeleteOnClose);
      wizard->show();
    });
  }
  if (o.show_patient) window.showPatientWindow(o.patient_full_screen);
  if (o.quit_after_s > 0) {
    QTimer::singleShot(static_cast<int>(o.quit_after_s * 1000), &window, [&window, o] {
      const bool saved = saveScreenshots(window, o);
      window.controller().stopSource();
      QApplication::exit(saved ? 0 : 1);
    });
  }
}

}  // namespace fj::ui
