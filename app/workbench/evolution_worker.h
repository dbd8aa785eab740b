#pragma once

#include <QObject>
#include <QString>
#include <atomic>
#include <optional>

#include "engine/eval/calibration.h"

namespace dyret {

/// Runs an evolution (a RunSession) on its own thread. Stopping is an atomic flag set directly
/// by the GUI; progress comes back as queued signals.
class EvolutionWorker : public QObject {
  Q_OBJECT

 public:
  /// Asks the running evolution to stop after the evaluations in flight (any thread).
  void requestStop() { stop_ = true; }
  /// Clears an earlier stop; called (from the GUI thread) when a run is queued, so a stop
  /// pressed before the run's slot starts still counts.
  void prepareRun() { stop_ = false; }

 public slots:
  /// Creates a run from a config text (`source`: the file it came from, for messages) and
  /// evolves it.
  /// @param calibration fitted parameters for every evaluation (the run keeps them); refused
  ///        (failed) when fitted on another robot than the experiment's
  void start(const QString& config_text, const QString& source, const QString& run_path,
             const std::optional<dyret::Calibration>& calibration = {});
  /// Continues a run where it stopped.
  void resume(const QString& run_path);

 signals:
  void progress(int generation, int generations, qint64 evaluations, qint64 total,
                double hypervolume);
  void stopped(const QString& run_path, bool finished);
  void failed(const QString& message);

 private:
  std::atomic<bool> stop_{false};
};

}  // namespace dyret
