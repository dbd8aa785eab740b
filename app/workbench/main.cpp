// dyret-workbench: the desktop application.
#include <QApplication>
#include <QCommandLineParser>
#include <QTimer>

#include <iostream>

#include "app/workbench/main_window.h"
#include "engine/core/error.h"
#include "engine/core/resource_paths.h"

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setApplicationName("DyRET Workbench");
  QApplication::setOrganizationName("dyret-workbench");
  QApplication::setApplicationVersion(DYRET_VERSION);

  QCommandLineParser parser;
  parser.setApplicationDescription("Design, evolve and supervise gaits and leg lengths of DyRET");
  parser.addHelpOption();
  parser.addVersionOption();
  QCommandLineOption urdf_option("urdf", "Robot description (default: the bundled DyRET).", "FILE");
  QCommandLineOption quit_option("quit-after-ms", "Close the window after N ms (scripts, tests).",
                                 "N");
  parser.addOption(urdf_option);
  parser.addOption(quit_option);
  parser.process(app);

  QString urdf = parser.value(urdf_option);
  if (urdf.isEmpty()) {
    try {
      urdf = QString::fromStdString(dyret::bundledRobotUrdf().string());
    } catch (const dyret::Error& e) {
      std::cerr << "dyret-workbench: " << e.what() << "\n";
      return 2;
    }
  }
  bool ok = true;
  const int quit_after_ms = parser.isSet(quit_option) ? parser.value(quit_option).toInt(&ok) : -1;
  if (!ok || (parser.isSet(quit_option) && quit_after_ms < 0)) {
    std::cerr << "dyret-workbench: --quit-after-ms: '" << parser.value(quit_option).toStdString()
              << "' is not a number of milliseconds\n";
    return 2;
  }

  dyret::MainWindow window(urdf);
  window.show();
  if (quit_after_ms >= 0) {
    QTimer::singleShot(quit_after_ms, &window, &QWidget::close);
  }
  return app.exec();
}
