// fingerjoint: the operator's application. Parses the command line, wires the main window, runs.
#include <QApplication>
#include <QCommandLineParser>
#include <QSurfaceFormat>
#include <QTimer>

#include "gui_startup.h"
#include "main_window.h"

int main(int argc, char** argv) {
  // VTK's OpenGL view needs a 3.2 core profile with a depth buffer (set before the application).
  QSurfaceFormat format;
  format.setVersion(3, 2);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setDepthBufferSize(24);
  QSurfaceFormat::setDefaultFormat(format);

  QApplication app(argc, argv);
  fj::ui::initialiseApplication(app);
  QCommandLineParser parser;
  const fj::ui::StartupOptions startup = fj::ui::parseCommandLine(app, parser);
  fj::ui::installTranslators(app, startup.language);
  fj::ui::MainWindow window;
  fj::ui::runStartup(window, startup);
  return app.exec();
}
