#include "app/workbench/responsiveness_benchmark.h"

#include <QApplication>
#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QTimer>
#include <algorithm>
#include <iostream>

#include "app/workbench/evolution_dock.h"
#include "app/workbench/main_window.h"
#include "app/workbench/responsiveness_probe.h"
#include "engine/core/error.h"
#include "engine/core/resource_paths.h"
#include "engine/core/text_file.h"
#include "engine/io/experiment_overrides.h"

namespace dyret {

int runResponsivenessBenchmark(MainWindow& window, int seconds) {
  window.show();
  auto* probe = new ResponsivenessProbe(window.robotView(), &window);
  // The P3 preset on one evolution thread: the evolution has the other core to itself.
  QString config;
  try {
    const auto preset = resourceDir() / "experiments" / "p3-14v8.yaml";
    config = QString::fromStdString(overrideExperimentKeys(
        readWholeFile(preset).value_or(""), preset.string(), {{"threads", "1"}}));
  } catch (const Error& e) {
    std::cerr << "dyret-workbench: " << e.what() << "\n";
    return 2;
  }
  const QString run = QDir::tempPath() + QString("/dyret-responsiveness-%1.db")
                                             .arg(QCoreApplication::applicationPid());
  QFile::remove(run);
  QTimer::singleShot(1000, &window, [&window, probe, config, run] {
    window.evolutionDock()->startRunFromText(config, "p3-14v8.yaml", run);
    probe->start();
  });
  QTimer::singleShot(1000 + seconds * 1000, &window, [probe, run] {
    auto fps = probe->framesPerSecond();
    std::sort(fps.begin(), fps.end());
    const double median_fps = fps.empty() ? 0.0 : fps[fps.size() / 2];
    const double min_fps = fps.empty() ? 0.0 : fps.front();
    std::cout << "{\"ui_max_stall_ms\": " << probe->maxStallMs()
              << ", \"ui_median_stall_ms\": " << probe->medianStallMs()
              << ", \"view_fps_median\": " << median_fps << ", \"view_fps_min\": " << min_fps
              << "}" << std::endl;
    for (const char* suffix : {"", "-wal", "-shm"}) {
      QFile::remove(run + suffix);
    }
    QApplication::exit(0);
  });
  return QApplication::exec();
}

}  // namespace dyret
