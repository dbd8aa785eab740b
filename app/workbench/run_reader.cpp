#include "app/workbench/run_reader.h"

#include <QFileInfo>

#include "engine/core/error.h"
#include "engine/kinematics/gait_analysis.h"
#include "engine/store/engine_transfer.h"
#include "engine/store/run_report_builder.h"
#include "engine/store/run_session.h"
#include "engine/store/run_store.h"
#include "widgets/pareto_plot_data.h"

namespace dyret {

bool RunReader::request(const QString& path) {
  bool expected = false;
  if (!busy_.compare_exchange_strong(expected, true)) {
    return false;
  }
  QMetaObject::invokeMethod(this, [this, path] { read(path); }, Qt::QueuedConnection);
  return true;
}

void RunReader::read(const QString& path) {
  try {
    const auto store = RunStore::open(path.toStdString(), RunAccess::kRead);
    const RunReport report = buildRunReport(*store);
    RunFileSummary summary;
    summary.file_name = QFileInfo(path).fileName();
    summary.evaluations = qint64(report.evaluations.size());
    summary.generations_done = int(report.generations.size());
    summary.generations_planned = report.generations_planned;
    summary.final_hypervolume = report.final_hypervolume;
    summary.finished = report.finished;
    summary.walks = report.problem == "dyret";
    if (const auto writer = store->writer();
        writer && !writer->stale && writer->process != currentProcess()) {
      summary.writer = tr("pid %1 on %2")
                           .arg(writer->process.pid)
                           .arg(QString::fromStdString(writer->process.host));
      summary.writer_detail = QString::fromStdString(writer->describe());
    }
    PlotData data;
    if (report.problem == "dyret") {
      const ExperimentConfig config = runConfig(*store);
      const DyretGenome genome = config.genome;
      data = plotDataFromReport(report, [&genome](const std::vector<double>& genes) {
        return genome.geneValues(genes);
      });
      // Front points the robot's servos cannot follow, at the run's voltage, on its robot.
      for (const auto& ind : report.front) {
        const Candidate candidate = genome.decode(ind.genes);
        const GaitPlanner planner(candidate.gait, candidate.morphology, candidate.rules());
        const GaitAnalysis analysis =
            analyzeGait(planner, dyretLegGeometries(candidate.morphology), config.voltage_v, 200,
                        LegJointLimits{}, config.robot.servos);
        if (!analysis.within_servo_limits) {
          std::string reason;
          for (const auto& [field, text] : faultReasons(candidate.gait, analysis)) {
            if (field == "frequency_hz")
              reason = text;
          }
          data.unfollowable.push_back({ind.id, reason});
        }
      }
      for (const auto& [id, disagreement] : heldDisagreements(*store))
        data.disagreement.push_back({id, disagreement});
    } else {
      data = plotDataFromReport(report);
    }
    busy_ = false;
    emit loaded(path, data, summary);
  } catch (const std::exception& e) {
    // Bad input names the file; anything else still must not leave the reader busy for ever.
    busy_ = false;
    const bool bad_input = dynamic_cast<const Error*>(&e) != nullptr;
    emit failed(path, bad_input ? QString::fromStdString(e.what())
                                : tr("%1: cannot read the run (%2)").arg(path, e.what()));
  }
}

}  // namespace dyret
