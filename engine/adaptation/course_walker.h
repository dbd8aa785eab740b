// engine/adaptation: what the adaptation loop asks of a robot walking a course: walk a gait on
// some leg lengths for a while, say what it measured and sensed. The simulated course walker
// is here; the physical robot's is the supervisor's.
#pragma once

#include <optional>
#include <string>

#include "engine/eval/evaluation.h"
#include "engine/eval/robot_revision.h"
#include "engine/model/morphology.h"

namespace dyret {

/// One walk on the course, as measured.
struct CourseWalk {
  bool fell{false};
  double distance_m{0.0};
  double duration_s{0.0};
  double energy_j{0.0};
  std::optional<double> cost_of_transport;  ///< none after a fall or without progress
  /// The terrain sensed during the walk (roughness, hardness); none when not sensed.
  std::optional<double> roughness_mse_mm2;
  std::optional<double> hardness;
};

class CourseWalker {
 public:
  virtual ~CourseWalker() = default;
  /// Walks `gait` on `morphology`: a measured walk by `protocol` (sensing the terrain), and
  /// also the walks while the legs move. The robot moves on along the course by the distance.
  virtual CourseWalk walk(const GaitParams& gait, const Morphology& morphology,
                          const EvaluationProtocol& protocol) = 0;
  /// How far along the course the robot is (m).
  virtual double positionM() const = 0;
  /// The surface under the robot now (for the oracle and the record; empty when unknown).
  virtual std::string surfaceHere() const = 0;
};

/// The simulated robot on a course: each walk is a fresh simulated evaluation at the robot's
/// place on the course, upright and facing along it (as an operator keeps the robot on its
/// path), the course's bumps from the seed and each walk's noise from the seed and the walk's
/// number.
class SimulatedCourseWalker : public CourseWalker {
 public:
  SimulatedCourseWalker(const RobotModel& model, const RobotRevision& robot,
                        std::shared_ptr<const Course> course, std::uint64_t seed);
  CourseWalk walk(const GaitParams& gait, const Morphology& morphology,
                  const EvaluationProtocol& protocol) override;
  double positionM() const override { return position_m_; }
  std::string surfaceHere() const override;

 private:
  const RobotModel& model_;
  const RobotRevision& robot_;
  std::shared_ptr<const Course> course_;
  std::uint64_t seed_;
  int walks_{0};
  double position_m_{0.0};
};

}  // namespace dyret
