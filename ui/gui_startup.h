// Start-up of the GUI: command line, translators, SIGTERM, --demo / --quit-after / --screenshot.
// Kept out of main() so that it can be tested.
#pragma once

#include <QString>

class QApplication;
class QCommandLineParser;

namespace fj::ui {

class MainWindow;

struct StartupOptions {
  bool demo = false;
  QString camera, video, images;
  double fps = 5.0;
  double quit_after_s = 0.0;  // 0: run until closed or SIGTERM
  QString screenshot, patient_screenshot;
  bool show_patient = false, patient_full_screen = false;
  QString language;  // empty: from the system locale or the settings
};

// Application name, organisation, version and the INI settings format.
void initialiseApplication(QApplication& app);
// Parses and handles --help / --version (which exit). Bad options print a message and exit 2.
StartupOptions parseCommandLine(QApplication& app, QCommandLineParser& parser);
// Loads the Qt and FingerJoint translations for `language` (or the stored / system language).
void installTranslators(QApplication& app, const QString& language);
// Starts the requested source, patient window, timers for --quit-after and the screenshots, and
// a SIGTERM handler that quits cleanly.
void runStartup(MainWindow& window, const StartupOptions& options);

}  // namespace fj::ui
