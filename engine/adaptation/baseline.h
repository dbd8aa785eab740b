// engine/adaptation: the P6 baseline: the fixed gait walked on every morphology of the 5 × 5
// grid, on each surface, with several seeds, sensing the terrain; and the map fitted from it.
#pragma once

#include <atomic>
#include <functional>
#include <vector>

#include "engine/eval/protocol.h"
#include "engine/eval/robot_revision.h"
#include "engine/model/robot_model.h"
#include "engine/sim/surface.h"
#include "engine/store/baseline_store.h"
#include "engine/terrain/cot_map_model.h"

namespace dyret {

struct BaselinePlan {
  RobotRevision robot;
  std::vector<Surface> surfaces;
  int seeds{3};
  EvaluationProtocol protocol;
  double frequency_hz{0.25};  ///< the robot's sensor walks ran the gait at 0.25 Hz
};

/// The manifest a plan writes (and must find to resume).
BaselineManifest baselineManifest(const BaselinePlan& plan);

/// The plan a baseline file was walked by (its robot, protocol, seeds and gait frequency; no
/// surfaces), to walk more on the same terms. @throws ConfigError naming `source`
BaselinePlan planOfBaseline(const BaselineManifest& manifest, const std::string& source);

/// One walk of the baseline: the conservative individual for the cell's leg lengths on the
/// surface, the seed as both the terrain's and the noise's.
BaselineWalk walkBaselineCell(const RobotModel& model, const BaselinePlan& plan, GridCell cell,
                              const Surface& surface, int seed);

/// Walks what the file does not hold yet, `threads` at a time, each written as it ends; the
/// result does not depend on the thread count. `progress(done, total)` after each walk.
void runBaseline(BaselineStore& store, const RobotModel& model, const BaselinePlan& plan,
                 int threads, const std::function<void(int, int)>& progress = {},
                 const std::atomic<bool>* stop = nullptr);

/// The map of a baseline: every upright walk with a cost of transport is a data point of its
/// cell (a fall or an invalid walk is not one).
CotMapModel baselineModel(const std::vector<BaselineWalk>& walks);

}  // namespace dyret
