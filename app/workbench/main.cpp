// dyret-workbench: the desktop application.
#include <QApplication>
#include <QCommandLineParser>
#include <QFileInfo>
#include <QIcon>
#include <QStatusBar>
#include <QTimer>
#include <iostream>
#include <optional>

#include "app/workbench/main_window.h"
#include "app/workbench/responsiveness_benchmark.h"
#include "engine/core/error.h"
#include "engine/core/resource_paths.h"
#include "engine/campaign/campaign_folder.h"
#include "engine/io/calibration_file.h"
#include "engine/io/course_file.h"
#include "engine/io/robot_revision_file.h"

int main(int argc, char** argv) {
  // Without a display Qt would abort; say what is missing instead.
  if (qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY") &&
      qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
    std::cerr << "dyret-workbench: no display (DISPLAY is not set); start it under a desktop "
                 "session or xvfb-run, or set QT_QPA_PLATFORM=offscreen\n";
    return 2;
  }
  QApplication app(argc, argv);
  // Settings and run folders under ~/.config/dyret and ~/.local/share/dyret/dyret-workbench.
  QApplication::setApplicationName("dyret-workbench");
  QApplication::setApplicationDisplayName("DyRET Workbench");
  QApplication::setOrganizationName("dyret");
  QApplication::setApplicationVersion(DYRET_VERSION);

  QCommandLineParser parser;
  parser.setApplicationDescription("Design, evolve and supervise gaits and leg lengths of DyRET");
  parser.addHelpOption();
  parser.addVersionOption();
  QCommandLineOption urdf_option("urdf", "Robot description (default: the robot revision's).",
                                 "FILE");
  QCommandLineOption robot_option(
      "robot",
      "Robot revision: dyret-2018, dyret-2019 or a revision file (default dyret-2018: the "
      "editor starts with the P2 base gait, made for it).",
      "R");
  parser.addOption(robot_option);
  QCommandLineOption quit_option("quit-after-ms", "Close the window after N ms (scripts, tests).",
                                 "N");
  QCommandLineOption open_option("open", "Open a run file (it refreshes while a CLI writes it).",
                                 "RUN.db");
  parser.addOption(open_option);
  QCommandLineOption campaign_option(
      "campaign", "Open a campaign folder (from dyret-cli campaign; it refreshes while it runs).",
      "DIR");
  parser.addOption(campaign_option);
  QCommandLineOption measure_option(
      "measure-responsiveness",
      "Benchmark: evolve an experiment beside the window for N seconds while measuring "
      "the UI thread's stalls and the 3D view's frame rate; print JSON and exit.",
      "N");
  parser.addOption(measure_option);
  QCommandLineOption evolution_threads_option(
      "evolution-threads",
      "With --measure-responsiveness: the evolution's threads (0: idle; default 2).", "N");
  parser.addOption(evolution_threads_option);
  QCommandLineOption load_option(
      "load", "With --measure-responsiveness: N busy threads more, as another program's load.",
      "N");
  parser.addOption(load_option);
  QCommandLineOption gait_option("gait", "Open a gait file in the editor.", "FILE");
  QCommandLineOption course_option(
      "course", "Walk a terrain course in the live simulation (mixed, mixed-unseen or a file).",
      "COURSE");
  parser.addOption(course_option);
  QCommandLineOption baseline_option(
      "baseline", "Open a terrain baseline (from dyret-cli terrain baseline) in the Terrain dock.",
      "FILE");
  parser.addOption(baseline_option);
  QCommandLineOption adapt_option(
      "adapt", "With --baseline: adapt the legs on this course at once (seed 1).", "COURSE");
  parser.addOption(adapt_option);
  QCommandLineOption calibration_option(
      "calibration",
      "Simulate with a calibration file (from dyret-cli calibrate); runs started here keep it.",
      "FILE");
  parser.addOption(calibration_option);
  QCommandLineOption physics_option(
      "physics", "Physics engine of the live simulation: bullet (default) or mujoco.", "ENGINE");
  parser.addOption(physics_option);
  QCommandLineOption screenshot_option("screenshot",
                                       "Save a picture of the whole window, then exit.", "PNG");
  QCommandLineOption after_option("after-ms", "Wait this long before --screenshot (default 2000).",
                                  "N");
  parser.addOption(urdf_option);
  parser.addOption(quit_option);
  parser.addOption(gait_option);
  parser.addOption(screenshot_option);
  parser.addOption(after_option);
  parser.process(app);

  dyret::RobotRevision robot;
  QString urdf = parser.value(urdf_option);
  try {
    robot = dyret::resolveRobotRevision(
        parser.isSet(robot_option) ? parser.value(robot_option).toStdString()
                                   : std::string("dyret-2018"));
    if (urdf.isEmpty()) {
      urdf = QString::fromStdString(robot.urdfPath().string());
    }
  } catch (const dyret::Error& e) {
    std::cerr << "dyret-workbench: " << e.what() << "\n";
    return 2;
  }
  std::optional<dyret::Calibration> calibration;
  if (parser.isSet(calibration_option)) {
    const std::string path = parser.value(calibration_option).toStdString();
    try {
      calibration = dyret::loadCalibration(path);
      dyret::checkCalibrationRobot(*calibration, robot.name, path);
    } catch (const dyret::Error& e) {
      std::cerr << "dyret-workbench: " << e.what() << "\n";
      return 2;
    }
  }
  auto physics = dyret::PhysicsEngine::kBullet;
  if (parser.isSet(physics_option)) {
    const std::string name = parser.value(physics_option).toStdString();
    const auto engine = dyret::parsePhysicsEngine(name);
    if (!engine || !dyret::physicsEngineBuilt(*engine)) {
      std::cerr << "dyret-workbench: --physics: '" << name << "' is not "
                << (engine ? "in this build (install libmujoco-dev and build again)"
                           : "bullet or mujoco")
                << "\n";
      return 2;
    }
    physics = *engine;
  }
  bool ok = true;
  const int quit_after_ms = parser.isSet(quit_option) ? parser.value(quit_option).toInt(&ok) : -1;
  if (!ok || (parser.isSet(quit_option) && quit_after_ms < 0)) {
    std::cerr << "dyret-workbench: --quit-after-ms: '" << parser.value(quit_option).toStdString()
              << "' is not a number of milliseconds\n";
    return 2;
  }

  const int after_ms = parser.isSet(after_option) ? parser.value(after_option).toInt(&ok) : 2000;
  if (!ok || after_ms < 0) {
    std::cerr << "dyret-workbench: --after-ms: '" << parser.value(after_option).toStdString()
              << "' is not a number of milliseconds\n";
    return 2;
  }

  try {
    QApplication::setWindowIcon(QIcon(QString::fromStdString(
        (dyret::resourceDir() / "desktop" / "dyret-workbench.svg").string())));
  } catch (const dyret::Error&) {
  }
  dyret::MainWindow window(urdf, robot);
  if (calibration) {
    window.setCalibration(calibration, QFileInfo(parser.value(calibration_option)).fileName());
  }
  if (physics != dyret::PhysicsEngine::kBullet) {
    window.setPhysics(physics);
  }
  if (parser.isSet(gait_option) && !window.openGaitFile(parser.value(gait_option))) {
    std::cerr << "dyret-workbench: " << window.statusBar()->currentMessage().toStdString() << "\n";
    return 2;
  }
  if (parser.isSet(measure_option)) {
    const int seconds = parser.value(measure_option).toInt(&ok);
    if (!ok || seconds < 2 || seconds > 600) {
      std::cerr << "dyret-workbench: --measure-responsiveness: '"
                << parser.value(measure_option).toStdString()
                << "' is not a number of seconds in 2..600\n";
      return 2;
    }
    const auto count = [&](const QCommandLineOption& option, int fallback) {
      if (!parser.isSet(option))
        return fallback;
      bool number = false;
      const int n = parser.value(option).toInt(&number);
      return number && n >= 0 && n <= 16 ? n : -1;
    };
    const int evolution_threads = count(evolution_threads_option, 2);
    const int load = count(load_option, 0);
    if (evolution_threads < 0 || load < 0) {
      std::cerr << "dyret-workbench: --evolution-threads and --load take a number in 0..16\n";
      return 2;
    }
    return dyret::runResponsivenessBenchmark(window, seconds, evolution_threads, load);
  }
  if (parser.isSet(open_option)) {
    window.openRun(parser.value(open_option));
  }
  if (parser.isSet(campaign_option)) {
    try {
      dyret::openCampaignFolder(parser.value(campaign_option).toStdString());
    } catch (const dyret::Error& e) {
      std::cerr << "dyret-workbench: --campaign: " << e.what() << "\n";
      return 2;
    }
    window.openCampaign(parser.value(campaign_option));
  }
  for (const QCommandLineOption* option : {&course_option, &adapt_option}) {
    if (!parser.isSet(*option)) {
      continue;
    }
    try {
      dyret::resolveCourse(parser.value(*option).toStdString(),
                           "--" + option->names()[0].toStdString());
    } catch (const dyret::Error& e) {
      std::cerr << "dyret-workbench: " << e.what() << "\n";
      return 2;
    }
  }
  if (parser.isSet(course_option)) {
    window.walkCourse(parser.value(course_option));
  }
  if (parser.isSet(adapt_option) && !parser.isSet(baseline_option)) {
    std::cerr << "dyret-workbench: --adapt needs --baseline\n";
    return 2;
  }
  if (parser.isSet(baseline_option)) {
    if (!window.openBaseline(parser.value(baseline_option))) {
      std::cerr << "dyret-workbench: --baseline: "
                << window.statusBar()->currentMessage().toStdString() << "\n";
      return 2;
    }
    if (parser.isSet(adapt_option)) {
      window.startAdaptation(parser.value(adapt_option));
    }
  }
  window.show();
  if (parser.isSet(screenshot_option)) {
    const QString path = parser.value(screenshot_option);
    QTimer::singleShot(after_ms, &window, [&window, path] {
      const bool saved = window.grab().save(path);
      if (!saved) {
        std::cerr << "dyret-workbench: --screenshot: cannot write " << path.toStdString() << "\n";
      }
      QApplication::exit(saved ? 0 : 2);
    });
  }
  if (quit_after_ms >= 0) {
    QTimer::singleShot(quit_after_ms, &window, &QWidget::close);
  }
  return app.exec();
}
