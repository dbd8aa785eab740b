#include "app/workbench/run_reader.h"

#include <QFileInfo>

#include "engine/core/error.h"
#include "engine/store/run_report_builder.h"
#include "engine/store/run_store.h"
#include "widgets/pareto_plot_data.h"

namespace dyret {

bool RunReader::request(const QString& path) {
  bool expected = false;
  if (!busy_.compare_exchange_strong(expected, true)) {
    return false;
  }
  QMetaObject::invokeMethod(this, "read", Qt::QueuedConnection, Q_ARG(QString, path));
  return true;
}

void RunReader::read(const QString& path) {
  try {
    const auto store = RunStore::open(path.toStdString(), true);
    const RunReport report = buildRunReport(*store);
    RunFileSummary summary;
    summary.file_name = QFileInfo(path).fileName();
    summary.evaluations = qint64(report.evaluations.size());
    summary.generations_done = int(report.generations.size());
    summary.generations_planned = report.generations_planned;
    summary.final_hypervolume = report.final_hypervolume;
    const PlotData data = plotDataFromReport(report);
    busy_ = false;
    emit loaded(path, data, summary);
  } catch (const Error& e) {
    busy_ = false;
    emit failed(path, QString::fromStdString(e.what()));
  }
}

}  // namespace dyret
