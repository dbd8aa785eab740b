// engine/adaptation: the robot's continuous adaptation of its legs while it walks a course
// (`dyret-facts.md` §8.3), and the two it is compared with: one static morphology all the way,
// and an oracle that always stands on the best legs for the terrain under it.
#pragma once

#include <atomic>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "engine/adaptation/baseline.h"
#include "engine/adaptation/course_walker.h"
#include "engine/terrain/adaptation_step.h"
#include "engine/terrain/cot_map_model.h"

namespace dyret {

enum class AdaptationPolicy {
  kAdaptive,  ///< the robot's rule: the best neighbour if predicted below the measured COT
  kStatic,    ///< the start cell all the way
  kOracle,    ///< the best cell for the terrain under the robot, its legs changed at no cost
};
std::string_view policyName(AdaptationPolicy policy);

struct AdaptationSettings {
  EvaluationProtocol measured_walk;  ///< each iteration's measured walk (the robot's: 15 s)
  double frequency_hz{0.25};         ///< the conservative individual's, as in the baseline
  double actuator_speed_mm_per_s{1.0};
  double step_walk_s{5.0};      ///< the robot walks in steps this long while its legs move
  int max_iterations{96};       ///< the robot's experiment stopped at 96
  double course_length_m{0.0};  ///< stop once this far along (0: never, only max_iterations)
  MorphologyLimits limits;      ///< the robot revision's
};

/// The settings that walk a course as the baseline was walked: its protocol for the measured
/// walks, its gait frequency, its robot's leg ranges.
AdaptationSettings adaptationSettingsFor(const BaselinePlan& plan, int max_iterations = 96);

/// One iteration: the measured walk on a cell, the map's answer, and the walks while the legs
/// moved to the next cell.
struct AdaptationIteration {
  int iteration{0};
  GridCell cell;
  double start_m{0.0};
  std::string surface;  ///< under the robot at the start of the measured walk
  CourseWalk measured;
  GridCell next;
  std::optional<double> predicted_next_cot;  ///< the map's COT for `next` (adaptive only)
  int transition_walks{0};
  double transition_distance_m{0.0};
  double transition_energy_j{0.0};
  double transition_s{0.0};
};

struct AdaptationRun {
  AdaptationPolicy policy{AdaptationPolicy::kAdaptive};
  std::vector<AdaptationIteration> iterations;
  double distance_m{0.0};  ///< all walks, measured and while the legs moved
  double energy_j{0.0};
  double duration_s{0.0};
  double measured_distance_m{0.0};  ///< the measured walks only
  double measured_energy_j{0.0};
  int falls{0};
  bool completed{false};  ///< reached the course's end within the iterations
  /// Cost of transport of the measured walks over the course: their energy / (m g their
  /// distance). As on the robot, the walks while the legs move are not measured: each such
  /// step is a short walk from a standstill, cheaper per metre than a 15 s walk in simulation,
  /// so counting them would favour whichever policy moves its legs most.
  std::optional<double> cost_of_transport;
  /// All walks' energy / (m g all distance), the leg-moving steps included.
  std::optional<double> overall_cost_of_transport;
};

/// The best cell per surface for the oracle.
using OracleCells = std::map<std::string, GridCell>;

/// Walks the course with `walker` from `start` by `policy`. The adaptive policy queries and
/// refits `map` (a copy: the caller's baseline stays as it was). `progress(iteration)` after
/// each iteration; `stop` set ends the run before the next iteration.
AdaptationRun runAdaptation(CourseWalker& walker, AdaptationPolicy policy, GridCell start,
                            CotMapModel map, const OracleCells& oracle,
                            const AdaptationSettings& settings, double mass_kg,
                            const std::function<void(const AdaptationIteration&)>& progress = {},
                            const std::atomic<bool>* stop = nullptr);

}  // namespace dyret
