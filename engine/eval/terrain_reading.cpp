#include "engine/eval/terrain_reading.h"

namespace dyret {

void TerrainSummariser::add(const TerrainReading& reading) {
  if (reading.roughness) {
    ++frames_;
    if (reading.inlier_fraction > kCountedInlierFraction) {
      ++counted_;
      mse_sum_ += reading.roughness->mse_mm2;
    }
  }
  if (reading.hardness) {
    ++hardness_n_;
    hardness_sum_ += *reading.hardness;
  }
}

TerrainSummary TerrainSummariser::summary() const {
  TerrainSummary s;
  s.frames = frames_;
  s.frames_counted = counted_;
  s.roughness_mse_mm2 = counted_ >= kMinCountedFrames ? mse_sum_ / counted_ : 0.0;
  s.hardness_readings = hardness_n_;
  s.hardness = hardness_n_ > 0 ? hardness_sum_ / hardness_n_ : 0.0;
  return s;
}

}  // namespace dyret
