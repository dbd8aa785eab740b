#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace dyret {

class PhysicsWorld;

/// The robot at the end of one control period as the physics saw it: the body and the four feet
/// (world frame, m), which feet touch the ground and how hard. What `evaluate --trace` writes.
struct FootTraceRow {
  double time_s{0.0};
  Eigen::Vector3d body_m{Eigen::Vector3d::Zero()};
  double yaw_rad{0.0};
  Eigen::Vector3d body_velocity_m_per_s{Eigen::Vector3d::Zero()};
  std::array<Eigen::Vector3d, 4> feet_m{};  ///< foot sphere centres, leg order FL FR BR BL
  std::array<bool, 4> contact{};
  std::array<double, 4> normal_force_n{};  ///< the ground's upward force on each foot
  bool walking{false};  ///< in a walk of the protocol (not standing or moving to the start pose)
};

FootTraceRow footTraceRow(const PhysicsWorld& world, bool walking);

/// The rows as CSV, a header line first (time_s, walking, body_x_m ... bl_fz_n).
std::string footTraceCsv(const std::vector<FootTraceRow>& rows);

/// How far the feet slid while on the ground along the way the body was walking (its heading,
/// forwards or backwards as it went over the second either side), over the periods of the walks
/// in which it went at least `min_body_speed` that way: positive when a foot slid along with the
/// body, negative when it slipped back. A walk faster than its gait's stance speed has feet that
/// slide its way, or a longer stride than the gait's (feet that land early).
struct StanceSlip {
  std::array<double, 4> slid_m{};    ///< per leg, FL FR BR BL
  std::array<double, 4> stance_s{};  ///< time each foot was on the ground in those periods
  double body_travel_m{0.0};         ///< the body's own travel in those periods
  double moving_s{0.0};              ///< how long the body was walking
  /// A leg's slide as a share of the body's travel (0 when the body did not move).
  double shareOfTravel(int leg) const {
    return body_travel_m > 0.0 ? slid_m[std::size_t(leg)] / body_travel_m : 0.0;
  }
};
StanceSlip stanceSlip(const std::vector<FootTraceRow>& rows, double min_body_speed_m_per_s = 0.005);

}  // namespace dyret
