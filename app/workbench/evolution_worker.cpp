#include "app/workbench/evolution_worker.h"

#include "engine/core/error.h"
#include "engine/io/experiment_config.h"
#include "engine/store/run_session.h"

namespace dyret {

namespace {

void runSession(RunSession& session, std::atomic<bool>& stop, EvolutionWorker& worker) {
  session.run->run(&stop, [&worker](const RunProgress& p) {
    emit worker.progress(p.generation, p.generations, p.evaluations, p.evaluations_total,
                         p.hypervolume);
  });
  if (stop) {
    session.store->recordEvent("pause", 0, "paused from the workbench");
  } else if (session.run->finished()) {
    session.store->recordEvent("finish", 0, "all generations evaluated");
  }
}

}  // namespace

void EvolutionWorker::start(const QString& config_text, const QString& source,
                            const QString& run_path) {
  stop_ = false;
  // No exception may leave a slot.
  try {
    const std::string text = config_text.toStdString();
    bool finished = false;
    {
      // Closed before saying so: the file has no writer once "stopped" arrives.
      auto session = startRun(run_path.toStdString(),
                              parseExperimentConfig(text, source.toStdString()), text, false);
      runSession(*session, stop_, *this);
      finished = session->run->finished();
    }
    emit stopped(run_path, finished);
  } catch (const std::exception& e) {
    emit failed(QString::fromStdString(e.what()));
  }
}

void EvolutionWorker::resume(const QString& run_path) {
  stop_ = false;
  try {
    bool finished = false;
    {
      auto session = resumeRun(run_path.toStdString());
      runSession(*session, stop_, *this);
      finished = session->run->finished();
    }
    emit stopped(run_path, finished);
  } catch (const std::exception& e) {
    emit failed(QString::fromStdString(e.what()));
  }
}

}  // namespace dyret
