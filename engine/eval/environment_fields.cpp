#include "engine/eval/environment_fields.h"

#include <stdexcept>

namespace dyret {

const ConfigFields<EvaluationEnvironment>& environmentFields() {
  using E = EvaluationEnvironment;
  static const ConfigFields<EvaluationEnvironment> fields = {
      numberField("voltage_v", "Servo supply voltage", "V", kMinSupplyV, kMaxSupplyV, 1,
                  &E::voltage_v),
      // Seeds go through JSON and doubles: whole numbers up to 2^53.
      integerField("terrain_seed", "Seed of the rough ground's bumps", 0, 9007199254740992.0,
                   &E::terrain_seed),
      flagField("keep_samples", "Keep the raw sensor samples", &E::keep_samples),
      flagField("strict_reachability", "Out-of-reach foot targets make the gait invalid",
                &E::strict_reachability),
  };
  return fields;
}

const ConfigField<EvaluationEnvironment>& environmentField(std::string_view key) {
  if (const auto* field = findField(environmentFields(), key)) {
    return *field;
  }
  throw std::logic_error("no environment field " + std::string(key));
}

}  // namespace dyret
