#pragma once

#include <QObject>
#include <QString>
#include <atomic>

#include "widgets/plot_data.h"

namespace dyret {

/// What the evolution dock's status line says of a run file.
struct RunFileSummary {
  QString file_name;
  qint64 evaluations{0};
  int generations_done{0};
  int generations_planned{0};
  double final_hypervolume{0.0};
  bool finished{false};
  /// The process writing the run, when another one does ("pid 12 on lab-pc"); empty if none.
  QString writer;
  QString writer_detail;  ///< with when it started and its last heartbeat
};

/// Reads a run file (read-only, beside whoever writes it) and turns it into plot data on its own
/// thread, so the UI thread never waits for SQLite or the report. One read at a time: a request
/// while one is in flight is dropped (the next timer tick asks again).
class RunReader : public QObject {
  Q_OBJECT

 public:
  /// True while a read is queued or running (any thread).
  bool busy() const { return busy_; }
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

Q_DECLARE_METATYPE(dyret::PlotData)
Q_DECLARE_METATYPE(dyret::RunFileSummary)
