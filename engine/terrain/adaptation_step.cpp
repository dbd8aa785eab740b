#include "engine/terrain/adaptation_step.h"

#include "engine/core/demand.h"

namespace dyret {

GridCell nextCell(GridCell current, const std::array<CotPrediction, 25>& map, double measured_cot) {
  DYRET_DEMAND(current.femur >= 0 && current.femur < 5 && current.tibia >= 0 && current.tibia < 5);
  GridCell best = current;
  double best_cot = measured_cot;
  for (int femur = current.femur - 1; femur <= current.femur + 1; ++femur) {
    for (int tibia = current.tibia - 1; tibia <= current.tibia + 1; ++tibia) {
      const GridCell cell{femur, tibia};
      if (femur < 0 || femur > 4 || tibia < 0 || tibia > 4 || cell == current) {
        continue;
      }
      const CotPrediction& p = map[static_cast<std::size_t>(cell.index())];
      if (p.known() && p.cot < best_cot) {
        best = cell;
        best_cot = p.cot;
      }
    }
  }
  return best;
}

}  // namespace dyret
