// engine/eval: evaluation protocols, objectives (speed, stability, cost of transport), fall
// detection and the simulated evaluation of one candidate. Depends on core/ .. sim/.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace dyret {

/// The thesis' fall: the body tilting further than this from upright (rad).
inline constexpr double kFallTiltRad = 0.6;

/// The steps of a protocol, as the protocol runner enters them.
enum class ProtocolStage { kSettle, kStartPose, kWalk, kScore };

/// How one candidate is walked and measured.
struct EvaluationProtocol {
  std::string name{"p3"};
  double distance_m{1.5};         ///< a walk ends when it has covered this far ...
  double timeout_s{15.0};         ///< ... or after this long
  bool walk_back{true};           ///< then the same distance back in reverse; results are averaged
  bool forward_axis_only{false};  ///< speed from the forward displacement only (P4)
  double settle_s{0.5};           ///< standing still before moving to the start pose
  double fall_tilt_rad{kFallTiltRad};  ///< tilting further than this is a fall
  bool operator==(const EvaluationProtocol&) const = default;
};

/// p1: 1 m there and back, 10 s each; p3: 1.5 m there and back, 15 s each; p4: 1 m forward,
/// 10 s, forward axis only; final: 1.5 m or 15 s forward.
const std::vector<EvaluationProtocol>& protocolPresets();
std::optional<EvaluationProtocol> findProtocol(const std::string& name);

}  // namespace dyret
