// engine/adaptation: P6's comparison: the adaptive legs against the best all-round static
// morphology and the oracle, over seeds, on courses, with Mann–Whitney U and Holm's correction.
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "engine/adaptation/adaptation_loop.h"
#include "engine/adaptation/baseline.h"
#include "engine/sim/course.h"
#include "engine/stats/nonparametric.h"

namespace dyret {

/// The cell with the lowest mean over the surfaces of its mean cost of transport there; a cell
/// that fell on some surface, or never walked one, is out. None when every cell is out.
std::optional<GridCell> bestStaticCell(const std::vector<BaselineWalk>& walks);

/// Per surface, the cell with the lowest mean cost of transport of its upright walks, among
/// the cells that never fell there (among all cells when every one fell at least once).
OracleCells bestCellPerSurface(const std::vector<BaselineWalk>& walks);

/// The surfaces among `surfaces` that the baseline never walked (each once, in order).
std::vector<Surface> unseenSurfaces(const std::vector<BaselineWalk>& baseline,
                                    const std::vector<Surface>& surfaces);

/// The oracle's cells for `surfaces`: from the baseline's walks, and for a surface the baseline
/// never walked, from walking every cell there as the baseline would (`walked()` after each).
OracleCells oracleCells(const RobotModel& model, const BaselinePlan& plan,
                        const std::vector<BaselineWalk>& baseline,
                        const std::vector<Surface>& surfaces, int threads,
                        const std::function<void()>& walked = {});

inline constexpr std::array<AdaptationPolicy, 3> kComparedPolicies{
    AdaptationPolicy::kAdaptive, AdaptationPolicy::kStatic, AdaptationPolicy::kOracle};

struct ComparisonPlan {
  BaselinePlan baseline;  ///< the robot, protocol and gait of the baseline (and its seeds)
  std::vector<std::shared_ptr<const Course>> courses;
  int seeds{10};
  AdaptationSettings settings;  ///< course_length_m is each course's own
};

struct PolicyTest {
  std::string course;
  AdaptationPolicy a{AdaptationPolicy::kAdaptive};
  AdaptationPolicy b{AdaptationPolicy::kStatic};
  MannWhitneyResult test;
  double holm_p{1.0};
  double cliffs_delta{0.0};  ///< of a's costs against b's: negative when a's are lower
};

/// A policy's runs on one course, summed up.
struct PolicySummary {
  SampleSummary cot;          ///< of the runs' measured-walk costs of transport
  SampleSummary overall_cot;  ///< of the runs' costs with the leg-moving walks
  int falls{0};
  int completed{0};
  double leg_move_s{0.0};  ///< mean time per run spent walking while the legs moved
};

struct CourseComparison {
  std::string course;
  /// Per policy (kComparedPolicies' order), one run per seed (seed 1 first).
  std::array<std::vector<AdaptationRun>, 3> runs;
  /// Each run's cost of transport over the course (runs without one are left out).
  std::vector<double> costs(std::size_t policy) const;
  PolicySummary summary(std::size_t policy) const;
};

struct ComparisonReport {
  GridCell static_cell;  ///< also where the adaptive runs start
  OracleCells oracle;
  /// Surfaces of the courses the baseline never walked: their oracle cells come from walks
  /// made for the comparison.
  std::vector<std::string> unseen_surfaces;
  std::vector<CourseComparison> courses;
  std::vector<PolicyTest> tests;  ///< adaptive vs static and adaptive vs oracle on each course
};

/// Runs the comparison, `threads` runs at once (the result does not depend on it).
/// `progress(done, total)` after each run (and each walk of the unseen surfaces' sweep).
/// @throws ConfigError when the baseline leaves no static cell
ComparisonReport compareAdaptation(const RobotModel& model, const ComparisonPlan& plan,
                                   const std::vector<BaselineWalk>& baseline, int threads,
                                   const std::function<void(int, int)>& progress = {});

}  // namespace dyret
