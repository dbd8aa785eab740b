#pragma once

#include <QObject>
#include <QString>
#include <atomic>

#include "app/workbench/metatypes.h"

namespace dyret {

/// Reads a run file (read-only, beside whoever writes it) and turns it into plot data on its own
/// thread, so the UI thread never waits for SQLite or the report. One read at a time: a request
/// while one is in flight is dropped (the next timer tick asks again).
class RunReader : public QObject {
  Q_OBJECT

 public:
  /// Queues a read of `path` unless one is in flight; returns whether it was queued.
  bool request(const QString& path);

 signals:
  void loaded(const QString& path, const dyret::PlotData& data,
              const dyret::RunFileSummary& summary);
  void failed(const QString& path, const QString& message);

 private slots:
  void read(const QString& path);

 private:
  std::atomic<bool> busy_{false};
};

}  // namespace dyret
