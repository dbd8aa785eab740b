#pragma once

#include "engine/gait/gait_params.h"
#include "engine/gait/ground_height.h"
#include "engine/model/morphology.h"

namespace dyret {

/// What is walked and evaluated: a gait on a body, with the rule for its ground height.
struct Candidate {
  GaitParams gait{HighLevelGait{}};
  Morphology morphology;
  GroundHeightRule ground;
};

}  // namespace dyret
