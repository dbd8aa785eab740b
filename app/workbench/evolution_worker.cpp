#include "app/workbench/evolution_worker.h"

#include "app/workbench/thread_priority.h"
#include "engine/core/error.h"
#include "engine/io/calibration_file.h"
#include "engine/io/experiment_config.h"
#include "engine/store/run_session.h"

namespace dyret {

namespace {

bool runSession(RunSession& session, std::atomic<bool>& stop, EvolutionWorker& worker) {
  return runToTheEnd(
             session, &stop,
             [&worker](const RunProgress& p) {
               emit worker.progress(p.generation, p.generations, p.evaluations,
                                    p.evaluations_total, p.hypervolume);
             },
             "paused from the workbench")
      .finished;
}

}  // namespace

void EvolutionWorker::start(const QString& config_text, const QString& source,
                            const QString& run_path,
                            const std::optional<Calibration>& calibration) {
  lowerCurrentThreadPriority();  // and the evaluation threads it starts
  // No exception may leave a slot.
  try {
    const std::string text = config_text.toStdString();
    bool finished = false;
    {
      // Closed before saying so: the file has no writer once "stopped" arrives.
      ExperimentConfig config = parseExperimentConfig(text, source.toStdString());
      if (calibration) {
        checkCalibrationRobot(*calibration, config.robot.name, "calibration");
        config.calibration = calibration;
      }
      auto session = startRun(run_path.toStdString(), config, text, false);
      finished = runSession(*session, stop_, *this);
    }
    emit stopped(run_path, finished);
  } catch (const std::exception& e) {
    emit failed(QString::fromStdString(e.what()));
  }
}

void EvolutionWorker::resume(const QString& run_path) {
  lowerCurrentThreadPriority();
  try {
    bool finished = false;
    {
      auto session = resumeRun(run_path.toStdString());
      finished = runSession(*session, stop_, *this);
    }
    emit stopped(run_path, finished);
  } catch (const std::exception& e) {
    emit failed(QString::fromStdString(e.what()));
  }
}

}  // namespace dyret
