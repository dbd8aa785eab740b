#pragma once

namespace dyret {

/// The servos' supply: DyRET's nominal voltage (a charged 4-cell LiPo, the thesis' 14.8 V), and
/// the range every model and input accepts.
inline constexpr double kNominalSupplyV = 14.8;
inline constexpr double kMinSupplyV = 10.0;
inline constexpr double kMaxSupplyV = 16.0;

}  // namespace dyret
