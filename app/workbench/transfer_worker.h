#pragma once

#include <QObject>
#include <QString>
#include <atomic>

namespace dyret {

/// Walks a run's front in both physics engines (checkTransfer) on its own thread and keeps the
/// walks in the run file beside whoever writes it. A stop is honoured after the individual being
/// walked; what was walked stays.
class TransferWorker : public QObject {
  Q_OBJECT

 public:
  /// Asks the check to stop after the individual in flight (any thread).
  void requestStop() { stop_ = true; }
  /// Clears an earlier stop; called from the GUI thread when a check is queued.
  void prepareCheck() { stop_ = false; }

 public slots:
  /// @param times walks per individual and engine; @param tolerance flags beyond this
  void check(const QString& run_path, int times, double tolerance);

 signals:
  void progress(int done, int total, qint64 individual, double disagreement);
  void finished(const QString& run_path, int checked, int flagged, bool stopped);
  void failed(const QString& message);

 private:
  std::atomic<bool> stop_{false};
};

}  // namespace dyret
