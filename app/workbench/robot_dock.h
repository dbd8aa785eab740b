#pragma once

#include <QThread>
#include <QWidget>
#include <optional>

#include "engine/hw/hardware_robot.h"
#include "app/workbench/metatypes.h"

class QCheckBox;
class QLineEdit;
class QTimer;
class QPushButton;

namespace dyret {

class PanelOperator;
class RobotRunWorker;
class SupervisorPanel;

/// Supervised evolution on the physical robot (or its emulator) from the workbench: the ports,
/// New robot run / Resume robot run / Stop, and the supervisor panel. The run is an ordinary run
/// file, so the evolution dock shows its fronts as it grows.
class RobotDock : public QWidget {
  Q_OBJECT

 public:
  explicit RobotDock(QWidget* parent = nullptr);
  ~RobotDock() override;

  /// The robot's ports as the form has them.
  hw::HardwarePorts ports() const;
  void setPorts(const hw::HardwarePorts& ports, bool lockstep);
  /// Starts a run of a config text into `run_path` / resumes a robot run.
  void startRun(const QString& config_text, const QString& source, const QString& run_path);
  void resumeRun(const QString& run_path);
  bool running() const { return running_; }
  SupervisorPanel* panel() const { return panel_; }
  /// Where robot runs are made and looked for.
  static QString robotRunsFolder();
  PanelOperator* panelOperator() const { return operator_; }

 signals:
  /// A robot run file is being written (show it in the evolution dock).
  void runOpened(const QString& path);
  void message(const QString& text);
  /// The robot as measured, while a robot run is on; runFinished() when it ends.
  void robotScene(const dyret::SceneSnapshot& scene, const dyret::LiveReadout& readout);
  void runFinished();
  /// A robot run starts or stops writing its run file (no other run may write meanwhile).
  void runningChanged(bool running);

 private:
  void setRunning(bool running);
  /// Shows the newest reading in the panel and draws the measured robot (the draw timer).
  void showLatestReading();
  /// Draws the last measured robot again with `status` over it (a pause, the emergency stop).
  void redrawWithStatus(const std::string& status, bool alarm);

  QLineEdit* servo_;
  QLineEdit* board_;
  QLineEdit* imu_;
  QLineEdit* pose_;
  QCheckBox* lockstep_;
  QPushButton* start_;
  QPushButton* resume_;
  QPushButton* stop_;
  SupervisorPanel* panel_;
  PanelOperator* operator_;
  RobotRunWorker* worker_;
  QThread thread_;
  QTimer* draw_timer_;
  bool running_{false};
  bool frozen_{false};  ///< emergency-stopped: the view keeps the last measured pose
  std::optional<SceneSnapshot> last_scene_;
  LiveReadout last_readout_;
};

}  // namespace dyret
