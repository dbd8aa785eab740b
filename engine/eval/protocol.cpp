#include "engine/eval/protocol.h"

namespace dyret {

const std::vector<EvaluationProtocol>& protocolPresets() {
  static const std::vector<EvaluationProtocol> kPresets = {
      {"p1", 1.0, 10.0, true, false, 0.5, kFallTiltRad},
      {"p3", 1.5, 15.0, true, false, 0.5, kFallTiltRad},
      {"p4", 1.0, 10.0, false, true, 0.5, kFallTiltRad},
      {"final", 1.5, 15.0, false, false, 0.5, kFallTiltRad},
  };
  return kPresets;
}

std::optional<EvaluationProtocol> findProtocol(const std::string& name) {
  for (const auto& protocol : protocolPresets()) {
    if (protocol.name == name) {
      return protocol;
    }
  }
  return std::nullopt;
}

}  // namespace dyret
