#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>
#include <memory>

#include "app/workbench/metatypes.h"
#include "engine/eval/calibration.h"
#include "engine/eval/live_simulation.h"
#include "engine/gait/candidate.h"
#include "engine/model/robot_model.h"
#include "engine/model/supply_voltage.h"

namespace dyret {

/// Runs the live Simulation on its own thread at real time (times the speed factor) and sends
/// value snapshots back; every control arrives as a queued call.
class SimulationWorker : public QObject {
  Q_OBJECT

 public:
  /// @param config the robot revision's simulation (servos, pose rate)
  SimulationWorker(const RobotModel& model, const Candidate& candidate, const SimConfig& config);
  ~SimulationWorker() override;

 public slots:
  void start();
  void setGait(const dyret::GaitParams& gait);
  void setMorphology(const dyret::Morphology& morphology);
  /// One surface everywhere (leaves any course).
  void setSurface(const dyret::Surface& surface);
  /// A terrain course (a bundled name or a course file), its start at the origin.
  void setCourse(const QString& name_or_path);
  void setVoltage(double voltage_v);
  void setPaused(bool paused);
  void setSpeedFactor(double factor);
  void setWalking(bool walking);
  void stepOnce();
  void reset();
  /// Restarts the simulation on a new candidate (a clicked individual), walking.
  void load(const dyret::GaitParams& gait, const dyret::Morphology& morphology);
  /// Restarts the simulation on another robot revision: its controller's rules (in the
  /// candidate), its servos and pose rate (in the config).
  void setRobot(const dyret::Candidate& candidate, const dyret::SimConfig& config);
  /// Simulates with fitted parameters on top of the surface and the config (none: as they are);
  /// restarts the walk.
  void setCalibration(const std::optional<dyret::Calibration>& calibration);
  /// The engine the robot walks in: a fresh robot in it, at once.
  void setPhysics(dyret::PhysicsEngine engine);
  /// The servos' rotor inertia in the joints (SimConfig::servo_rotor_inertia); a calibration
  /// that records it still decides. A fresh robot, at once.
  void setRotorInertia(bool on);

 signals:
  void frame(const dyret::SceneSnapshot& scene, const dyret::LiveReadout& readout);
  void failed(const QString& message);

 private:
  template <typename Slot>
  void guard(Slot&& slot);
  void tick();
  void publish();
  /// A new Simulation of candidate_ and config_, keeping pause, speed and voltage.
  void restart();
  /// The surface and the config with the calibration applied.
  Surface simulatedSurface() const;
  SimConfig simulatedConfig() const;

  const RobotModel& model_;
  Candidate candidate_;
  SimConfig config_;
  Surface surface_{*findSurfacePreset("lab-carpet")};
  std::shared_ptr<const Course> course_;  ///< walked instead of surface_ when set
  std::optional<Calibration> calibration_;
  double voltage_v_{kNominalSupplyV};
  std::unique_ptr<Simulation> simulation_;
  QTimer* timer_{nullptr};
  QElapsedTimer clock_;
  double last_frame_ms_{0.0};
};

}  // namespace dyret
