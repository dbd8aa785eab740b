#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

namespace dyret {

/// Moves the feet from where they are to a gait's start pose one leg at a time, as the robot's
/// controller does before a walk (its IncPoseAdjuster): all feet down to the ground, then for
/// FR, FL, BL, BR in turn lean the body away from the leg (20 mm in x and y), lift it 60 mm,
/// carry it to its goal, set it down and lean back. One call of next() is one control tick
/// (50 Hz on the robot); each phase moves at most its step in mm per tick.
class StartPoseAdjuster {
 public:
  StartPoseAdjuster(const std::array<Eigen::Vector3d, 4>& current_mm,
                    const std::array<Eigen::Vector3d, 4>& goal_mm);

  /// The next foot targets (leg frames, mm); false once the goal pose has been sent.
  bool next(std::array<Eigen::Vector3d, 4>& targets_mm);
  /// Ticks needed in all (for progress displays).
  int totalTicks() const { return static_cast<int>(waypoints_.size()); }

 private:
  std::vector<std::array<Eigen::Vector3d, 4>> waypoints_;
  std::size_t next_{0};
};

}  // namespace dyret
