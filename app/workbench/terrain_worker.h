#pragma once

#include <QObject>
#include <QString>
#include <atomic>

#include "engine/adaptation/adaptation_loop.h"

namespace dyret {

/// Walks a P6 baseline or an adaptation run on its own thread. Stopping is an atomic flag set
/// directly by the GUI; progress comes back as queued signals.
class TerrainWorker : public QObject {
  Q_OBJECT

 public:
  void requestStop() { stop_ = true; }
  /// Clears an earlier stop (GUI thread, when work is queued).
  void prepare() { stop_ = false; }

 public slots:
  /// Walks (or resumes) the baseline of comma-separated surfaces into `out` on dyret-2019 by the
  /// final protocol.
  void walkBaseline(const QString& surfaces, int seeds, const QString& out, int threads);
  /// Walks the course adapting by `policy` (AdaptationPolicy), starting from the baseline's
  /// best all-round cell.
  void adapt(const QString& baseline, const QString& course, int policy, qint64 seed);

 signals:
  void baselineProgress(int done, int total);
  void baselineFinished(const QString& path, bool complete);
  void adaptationStarted(const QString& course, double course_length_m, int start_cell);
  void iterationDone(const dyret::AdaptationIteration& iteration);
  void adaptationFinished(const QString& summary);
  void failed(const QString& message);

 private:
  std::atomic<bool> stop_{false};
};

}  // namespace dyret
