// engine/terrain: the robot's rule for its next leg lengths while it walks
// (`dyret-facts.md` §8.3, `experiments_continueAdaptation`).
#pragma once

#include <array>

#include "engine/terrain/cot_map_model.h"

namespace dyret {

/// Among the 8 neighbours of `current` in the 5 × 5 grid, the one with the lowest predicted
/// cost of transport, but only if that is below the cost of transport measured in the last
/// walk; otherwise `current` (stay). Cells the map knows nothing of are never chosen; ties
/// go to the first in the robot's order (femur index, then tibia index, ascending).
GridCell nextCell(GridCell current, const std::array<CotPrediction, 25>& map, double measured_cot);

}  // namespace dyret
