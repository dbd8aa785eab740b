#include "app/workbench/responsiveness_benchmark.h"

#include <QApplication>
#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QTimer>
#include <algorithm>
#include <atomic>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include "app/workbench/evolution_dock.h"
#include "app/workbench/main_window.h"
#include "app/workbench/responsiveness_probe.h"
#include "engine/core/error.h"
#include "engine/core/resource_paths.h"
#include "engine/core/text_file.h"
#include "engine/io/experiment_overrides.h"
#include "engine/store/run_store.h"

namespace dyret {

int runResponsivenessBenchmark(MainWindow& window, int seconds, int evolution_threads, int load) {
  window.show();
  auto* probe = new ResponsivenessProbe(window.robotView(), &window);
  // Another program's load: busy threads at normal priority until the measurement ends.
  std::atomic<bool> stop_load{false};
  std::vector<std::thread> hogs;
  for (int i = 0; i < load; ++i) {
    hogs.emplace_back([&stop_load] {
      volatile double x = 1.0;
      while (!stop_load.load(std::memory_order_relaxed)) {
        for (int k = 0; k < 100000; ++k)
          x = x * 1.0000001 + 1e-9;
      }
    });
  }
  QString config;
  try {
    const auto preset = resourceDir() / "experiments" / "p3-14v8.yaml";
    config = QString::fromStdString(
        overrideExperimentKeys(readWholeFile(preset).value_or(""), preset.string(),
                               {{"threads", std::to_string(std::max(1, evolution_threads))}}));
  } catch (const Error& e) {
    std::cerr << "dyret-workbench: " << e.what() << "\n";
    return 2;
  }
  const QString run =
      QDir::tempPath() +
      QString("/dyret-responsiveness-%1.db").arg(QCoreApplication::applicationPid());
  QFile::remove(run);
  QTimer::singleShot(1000, &window, [&window, probe, config, run, evolution_threads] {
    if (evolution_threads > 0)
      window.evolutionDock()->startRunFromText(config, "p3-14v8.yaml", run);
    probe->start();
  });
  QTimer::singleShot(1000 + seconds * 1000, &window, [probe, run, evolution_threads, load] {
    auto fps = probe->framesPerSecond();
    std::sort(fps.begin(), fps.end());
    const double median_fps = fps.empty() ? 0.0 : fps[fps.size() / 2];
    const double min_fps = fps.empty() ? 0.0 : fps.front();
    // The window's smoothness must not come from a starved evolution: say what it did meanwhile.
    std::size_t evaluations = 0;
    if (evolution_threads > 0) {
      try {
        evaluations = RunStore::open(run.toStdString(), RunAccess::kRead)->evaluations().size();
      } catch (const Error&) {
        // no evaluation written yet
      }
    }
    std::cout << "{\"evolution_threads\": " << evolution_threads << ", \"load\": " << load
              << ", \"ui_max_stall_ms\": " << probe->maxStallMs()
              << ", \"ui_median_stall_ms\": " << probe->medianStallMs()
              << ", \"view_fps_median\": " << median_fps << ", \"view_fps_min\": " << min_fps
              << ", \"evaluations_stored\": " << evaluations << "}" << std::endl;
    for (const char* suffix : {"", "-wal", "-shm"}) {
      QFile::remove(run + suffix);
    }
    QApplication::exit(0);
  });
  const int code = QApplication::exec();
  stop_load = true;
  for (std::thread& t : hogs)
    t.join();
  return code;
}

}  // namespace dyret
