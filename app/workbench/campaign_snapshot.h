#pragma once

#include <QByteArray>
#include <QString>
#include <QVector>
#include <utility>

#include "engine/campaign/campaign_status.h"

namespace dyret {

/// A campaign folder as the campaign dock shows it (read on the reader's thread).
struct CampaignSnapshot {
  struct Run {
    QString name;
    QString group;
    CampaignRunStatus::State state{CampaignRunStatus::State::kNotStarted};
    qint64 evaluations{0};
    qint64 evaluations_planned{0};
    double hypervolume{0.0};
    QString path;     ///< its run file
    QString problem;  ///< why it is unreadable
  };
  QString dir;
  QString title;    ///< "p4-quick: 7 of 9 runs finished"
  QString summary;  ///< best group per budget, notes
  QVector<Run> runs;
  QVector<std::pair<QString, QByteArray>> plots;  ///< name, SVG (the report's plots)
  bool all_finished{false};
};

}  // namespace dyret
