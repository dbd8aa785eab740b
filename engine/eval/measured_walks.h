#pragma once

#include <string>
#include <vector>

#include "engine/eval/calibration.h"
#include "engine/eval/evaluation.h"
#include "engine/eval/robot_revision.h"

namespace dyret {

/// A gait walked on the robot under one condition, with what was measured (speed, m/min).
struct MeasuredCell {
  std::string condition;  ///< "lab carpet, 15 V": cells of one condition are compared pairwise
  std::string label;      ///< "tall, base"
  std::string gait_file;
  Candidate candidate;    ///< the gait on the morphology, the robot's controller rules
  Surface surface;
  double voltage_v{kNominalSupplyV};
  int n{0};  ///< walks measured
  double mean_m_per_min{0.0};
  double min_m_per_min{0.0};
  double max_m_per_min{0.0};
};

/// Measured walks of one robot under one protocol (a `dyret-measurements/1` file).
struct MeasuredWalks {
  std::string source;  ///< where the numbers come from
  RobotRevision robot;
  std::string protocol{"p3"};
  std::vector<MeasuredCell> cells;
};

/// One cell walked `seeds` times (noise seeds 1..seeds) by the walks' protocol on `environment`
/// with the robot's servos and rate, the cell's surface and voltage, and `calibration` on top
/// when given. The results do not depend on `threads`.
std::vector<EvaluationResult> walkMeasuredCell(const RobotModel& model, const MeasuredWalks& walks,
                                               const MeasuredCell& cell,
                                               EvaluationEnvironment environment, int seeds,
                                               int threads,
                                               const Calibration* calibration = nullptr);

}  // namespace dyret
