#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include "engine/sim/imu_model.h"
#include "engine/sim/physics_world.h"
#include "engine/sim/servo_model.h"

namespace dyret {

struct MocapSample {
  double time_s{0.0};
  Eigen::Vector3d position_m{Eigen::Vector3d::Zero()};
};

/// The robot's sensors in simulation, fed after every physics step: IMU and motion capture at
/// their rates (recorded while recording is on), servo power and energy, servo temperatures.
class SensorSuite {
 public:
  SensorSuite(const SimConfig& config, std::uint64_t noise_seed);

  void setVoltage(double voltage_v);
  void update(const PhysicsState& state);

  void setRecording(bool on) { recording_ = on; }
  void clearRecording();
  const std::vector<ImuSample>& imuSamples() const { return imu_samples_; }
  const std::vector<MocapSample>& mocapSamples() const { return mocap_samples_; }

  const ImuSample& lastImu() const { return last_imu_; }
  const MocapSample& lastMocap() const { return last_mocap_; }
  /// Electrical energy of the 12 servos since the start (J) and their power at the last step (W).
  double energyJ() const { return energy_j_; }
  double powerW() const { return power_w_; }
  /// Estimated winding temperature of each servo (deg C).
  const std::array<std::array<double, 3>, 4>& temperaturesC() const { return temperatures_c_; }

 private:
  SimConfig config_;
  std::array<ServoModel, 3> servos_;
  ImuModel imu_;
  std::mt19937_64 mocap_rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::array<std::array<ServoThermalModel, 3>, 4> thermal_{};
  std::array<std::array<double, 3>, 4> temperatures_c_{};
  double next_imu_s_{0.0};
  double next_mocap_s_{0.0};
  double last_imu_time_s_{0.0};
  Eigen::Vector3d last_imu_velocity_{Eigen::Vector3d::Zero()};
  bool recording_{false};
  std::vector<ImuSample> imu_samples_;
  std::vector<MocapSample> mocap_samples_;
  ImuSample last_imu_;
  MocapSample last_mocap_;
  double energy_j_{0.0};
  double power_w_{0.0};
};

}  // namespace dyret
