#pragma once

#include <vector>

#include "engine/model/morphology.h"

namespace dyret {

/// An order of visiting morphologies that keeps leg-length changes small, as on the robot:
/// greedy nearest neighbour (Chebyshev distance over the femur and tibia extensions, mm) from
/// `start`, reversed every other generation. Returns indices into `morphologies`.
std::vector<int> morphologyOrder(const std::vector<Morphology>& morphologies,
                                 const Morphology& start, bool reversed);

}  // namespace dyret
