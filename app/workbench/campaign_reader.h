#pragma once

#include <QObject>
#include <QString>
#include <atomic>

#include "app/workbench/metatypes.h"

namespace dyret {

/// Reads a campaign folder (its runs' status, the report and its plots) on its own thread, so
/// the UI never waits for the run files. One read at a time: a request while one is in flight
/// is dropped (the next refresh asks again).
class CampaignReader : public QObject {
  Q_OBJECT

 public:
  bool request(const QString& dir);

 signals:
  void loaded(const dyret::CampaignSnapshot& snapshot);
  void failed(const QString& dir, const QString& message);

 private:
  void read(const QString& dir);
  std::atomic<bool> busy_{false};
};

}  // namespace dyret
