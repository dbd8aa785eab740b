#include "engine/eval/environment_fields.h"

#include <stdexcept>

namespace dyret {

namespace {

/// A number of the evaluation noise, seen from the environment; the noise's on/off is the flag
/// "noise".
ConfigField<EvaluationEnvironment> noiseField(std::string key, std::string label, double min,
                                              double max, double EvaluationNoise::*member) {
  ConfigField<EvaluationEnvironment> f;
  f.key = std::move(key);
  f.label = std::move(label);
  f.kind = ConfigField<EvaluationEnvironment>::Kind::kNumber;
  f.min = min;
  f.max = max;
  f.decimals = 4;
  f.number = [member](const EvaluationEnvironment& e) { return e.noise.*member; };
  f.setNumber = [member](EvaluationEnvironment& e, double v) { e.noise.*member = v; };
  return f;
}

ConfigField<EvaluationEnvironment> noiseOnField() {
  ConfigField<EvaluationEnvironment> f;
  f.key = "noise";
  f.label = "Evaluation noise";
  f.kind = ConfigField<EvaluationEnvironment>::Kind::kFlag;
  f.max = 1.0;
  f.number = [](const EvaluationEnvironment& e) { return e.noise.enabled ? 1.0 : 0.0; };
  f.setNumber = [](EvaluationEnvironment& e, double v) { e.noise.enabled = v != 0.0; };
  return f;
}

}  // namespace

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
      noiseOnField(),
      noiseField("noise_friction_rel_sd", "Friction spread (relative sd)", 0.0, 0.5,
                 &EvaluationNoise::friction_rel_sd),
      noiseField("noise_stiffness_rel_sd", "Contact stiffness spread (relative sd)", 0.0, 0.5,
                 &EvaluationNoise::stiffness_rel_sd),
      noiseField("noise_start_yaw_sd_rad", "Start heading error (sd)", 0.0, 0.5,
                 &EvaluationNoise::start_yaw_sd_rad),
      noiseField("noise_start_position_sd_m", "Start position error (sd)", 0.0, 0.1,
                 &EvaluationNoise::start_position_sd_m),
      noiseField("noise_servo_position_sd_rad", "Servo position noise (sd)", 0.0, 0.1,
                 &EvaluationNoise::servo_position_sd_rad),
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
