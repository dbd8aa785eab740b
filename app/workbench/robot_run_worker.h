#pragma once

#include <QDateTime>
#include <QObject>
#include <QString>
#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "engine/robot_run/hardware_backend.h"
#include "engine/hw/hardware_robot.h"
#include "engine/eval/robot_backend.h"
#include "engine/model/morphology.h"
#include "engine/store/run_session.h"
#include "widgets/supervisor_panel.h"

namespace dyret {

class PanelOperator;

/// Runs a supervised evolution on the robot (a RunSession with the robot backend) on its own
/// thread. The emergency stop and the operator's fall signal are atomics the GUI sets directly.
class RobotRunWorker : public QObject {
  Q_OBJECT

 public:
  explicit RobotRunWorker(PanelOperator& op) : operator_(op) {}
  /// Torque off at once; the run stops (resumable).
  void emergencyStop() { emergency_stop_ = true; }
  /// Stop after the evaluation in flight.
  void requestStop() { stop_ = true; }
  /// Clears an earlier stop and emergency stop; called (from the GUI thread) when a run is
  /// queued, so a stop pressed before the run's slot starts still counts.
  void prepareRun() {
    stop_ = false;
    emergency_stop_ = false;
  }
  void signalFall() { operator_fall_ = true; }
  void clearFall() { operator_fall_ = false; }
  /// An operator's note for the individual being evaluated (recorded on the run's thread).
  void addNote(const QString& text);

  /// The newest reading since the last call, with the robot it was read from (any thread; the
  /// GUI's timer takes it ten times a second and draws it).
  struct LatestReading {
    SupervisedReading reading;
    bool walking{false};
    QString step;  ///< the supervisor's step when it was read ("walk", "cooldown", ...)
    std::shared_ptr<const RobotModel> model;
  };
  std::optional<LatestReading> takeLatestReading();

 public slots:
  /// Creates a run from a config text and evolves it on the robot at `ports`.
  void start(const QString& config_text, const QString& source, const QString& run_path,
             const dyret::hw::HardwarePorts& ports, bool lockstep);
  /// Continues a robot run.
  void resume(const QString& run_path, const dyret::hw::HardwarePorts& ports, bool lockstep);

 signals:
  void progress(int evaluations, int total);
  void stopped(const QString& run_path, bool finished, const QString& why);
  void failed(const QString& message);
  /// An event the run file has just recorded (the gate events, notes), for the event log.
  void eventRecorded(const QDateTime& at, const QString& kind, const QString& text);

 private:
  void run(const QString& run_path, const std::function<std::unique_ptr<RunSession>()>& open);
  BackendFactory factory(const hw::HardwarePorts& ports, bool lockstep);

  PanelOperator& operator_;
  std::atomic<bool> emergency_stop_{false};
  std::atomic<bool> operator_fall_{false};
  std::atomic<bool> stop_{false};
  hw::SupervisedRobotBackend* backend_{nullptr};
  std::mutex notes_mutex_;
  std::vector<std::string> notes_;
  std::mutex latest_mutex_;
  std::optional<LatestReading> latest_;
};

}  // namespace dyret
