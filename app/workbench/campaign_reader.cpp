#include "app/workbench/campaign_reader.h"

#include "engine/campaign/campaign_plots.h"
#include "engine/campaign/campaign_report.h"
#include "engine/campaign/campaign_status.h"
#include "engine/core/error.h"
#include "engine/core/format.h"

namespace dyret {

namespace {

QString summaryOf(const CampaignReport& report) {
  QStringList lines;
  for (const auto& b : report.budgets) {
    const auto& [best, q] = b.groups.front();
    lines << QObject::tr("%1 evaluations: best %2 (median hypervolume %3)")
                 .arg(b.budget)
                 .arg(QString::fromStdString(best))
                 .arg(QString::fromStdString(formatFixed(q.median, 4)));
  }
  for (const auto& note : report.notes) {
    lines << QString::fromStdString(note);
  }
  return lines.join('\n');
}

}  // namespace

bool CampaignReader::request(const QString& dir) {
  bool expected = false;
  if (!busy_.compare_exchange_strong(expected, true)) {
    return false;
  }
  QMetaObject::invokeMethod(
      this, [this, dir] { read(dir); }, Qt::QueuedConnection);
  return true;
}

void CampaignReader::read(const QString& dir) {
  try {
    const CampaignFolder folder = openCampaignFolder(dir.toStdString());
    CampaignSnapshot snapshot;
    snapshot.dir = dir;
    int finished = 0;
    for (const auto& status : campaignStatus(folder)) {
      CampaignSnapshot::Run run;
      run.name = QString::fromStdString(status.name);
      run.group = QString::fromStdString(status.group);
      run.state = status.state;
      run.evaluations = status.evaluations;
      run.evaluations_planned = status.evaluations_planned;
      run.hypervolume = status.hypervolume;
      run.problem = QString::fromStdString(status.problem);
      finished += status.state == CampaignRunStatus::State::kFinished ? 1 : 0;
      snapshot.runs.push_back(run);
    }
    for (std::size_t i = 0; i < folder.plan.runs.size(); ++i) {
      snapshot.runs[int(i)].path = QString::fromStdString(folder.runPath(folder.plan.runs[i]));
    }
    snapshot.all_finished = finished == snapshot.runs.size();
    snapshot.title = tr("%1: %2 of %3 runs finished")
                         .arg(QString::fromStdString(folder.plan.spec.name))
                         .arg(finished)
                         .arg(snapshot.runs.size());
    try {
      const CampaignReport report = buildCampaignReport(folder);
      snapshot.summary = summaryOf(report);
      for (const auto& [name, svg] : campaignPlotsSvg(report)) {
        snapshot.plots.push_back({QString::fromStdString(name), QByteArray::fromStdString(svg)});
      }
    } catch (const Error& e) {
      // An unreadable run: the table says which; the plots wait for it.
      snapshot.summary = QString::fromStdString(e.what());
    }
    busy_ = false;
    emit loaded(snapshot);
  } catch (const std::exception& e) {
    busy_ = false;
    emit failed(dir, QString::fromStdString(e.what()));
  }
}

}  // namespace dyret
