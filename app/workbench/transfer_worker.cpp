#include "app/workbench/transfer_worker.h"

#include "engine/core/error.h"
#include "engine/store/engine_transfer.h"
#include "engine/store/run_store.h"

namespace dyret {

void TransferWorker::check(const QString& run_path, int times, double tolerance) {
  try {
    const auto store = RunStore::open(run_path.toStdString(), RunAccess::kAnnotate);
    const TransferCheck check = checkTransfer(
        *store, false, times, tolerance,
        [this](const TransferRow& row, std::size_t done, std::size_t total) {
          emit progress(int(done), int(total), qint64(row.individual), row.disagreement);
          return !stop_;
        });
    emit finished(run_path, int(check.rows.size()), check.flagged, check.stopped);
  } catch (const Error& e) {
    emit failed(QString::fromStdString(e.what()));
  } catch (const std::exception& e) {
    emit failed(tr("%1: the transfer check failed (%2)").arg(run_path, e.what()));
  }
}

}  // namespace dyret
