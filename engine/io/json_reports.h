#pragma once

#include <string>

#include "engine/eval/evaluation.h"
#include "engine/eval/simulation_benchmark.h"
#include "engine/evo/run_report.h"
#include "engine/kinematics/gait_analysis.h"
#include "engine/kinematics/leg_kinematics.h"
#include "engine/model/morphology.h"
#include "engine/model/robot_model.h"

namespace dyret {

/// {"reachable": true, "coxa_rad": ..., "femur_rad": ..., "tibia_rad": ...} or
/// {"reachable": false, "reason": "..."}.
std::string ikResultJson(const IkResult& result);

/// The robot: name, mass, legs (hip position, joints, link lengths at the morphology), joints.
std::string robotModelJson(const RobotModel& model, const Morphology& morphology,
                           const std::string& source);

/// A gait's analysis: speed against the cap, reachability, peak joint speeds against limits.
std::string gaitAnalysisJson(const GaitAnalysis& analysis);

/// {"status", "ended_by", "speed_m_per_min", "stability", "cost_of_transport" (null when the robot
/// did not move or fell), "distance_m", "duration_s", "energy_j", "max_tilt_rad", "sim_steps",
/// "solver_iterations", "wall_s", "reason", "walks": [...]}.
std::string evaluationResultJson(const EvaluationResult& result);
/// Where an evaluation walked, every described field of it (environmentFields(), simFields()
/// under "sim"), with its surface's name and the protocol.
std::string environmentJson(const EvaluationEnvironment& environment, const std::string& protocol);

/// A run's report: {"run", "problem", "objectives", "reference", "finished", "generations":
/// [{"index", "evaluations", "hypervolume", "population": [{"id", "objectives": {name: value}}]}],
/// "final_hypervolume", "front", "best", "retries", "discarded", "scored_worst"}.
std::string runReportJson(const RunReport& report);

/// Every figure of the simulation benchmark, keys as the SimulationBenchmark fields.
std::string simulationBenchmarkJson(const SimulationBenchmark& bench);

}  // namespace dyret
