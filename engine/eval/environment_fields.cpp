#include "engine/eval/environment_fields.h"

#include <stdexcept>

namespace dyret {

namespace {

using E = EvaluationEnvironment;
using Noise = EvaluationNoise;

/// A number of the evaluation noise, seen from the environment.
ConfigField<E> noiseField(std::string key, std::string label, double min, double max,
                          double Noise::*member) {
  return nestedField(numberField(std::move(key), std::move(label), "", min, max, 4, member),
                     &E::noise);
}

}  // namespace

const ConfigFields<EvaluationEnvironment>& environmentFields() {
  static const ConfigFields<EvaluationEnvironment> fields = {
      numberField("voltage_v", "Servo supply voltage", "V", kMinSupplyV, kMaxSupplyV, 1,
                  &E::voltage_v),
      // Seeds go through JSON and doubles: whole numbers up to 2^53.
      integerField("terrain_seed", "Seed of the rough ground's bumps", 0, 9007199254740992.0,
                   &E::terrain_seed),
      flagField("keep_samples", "Keep the raw sensor samples", &E::keep_samples),
      flagField("strict_reachability", "Out-of-reach foot targets make the gait invalid",
                &E::strict_reachability),
      flagField("sense_terrain", "Sense the terrain (depth camera roughness, foot force hardness)",
                &E::sense_terrain),
      nestedField(flagField("noise", "Evaluation noise", &Noise::enabled), &E::noise),
      noiseField("noise_friction_rel_sd", "Friction spread (relative sd)", 0.0, 0.5,
                 &Noise::friction_rel_sd),
      noiseField("noise_stiffness_rel_sd", "Contact stiffness spread (relative sd)", 0.0, 0.5,
                 &Noise::stiffness_rel_sd),
      noiseField("noise_start_yaw_sd_rad", "Start heading error (sd)", 0.0, 0.5,
                 &Noise::start_yaw_sd_rad),
      noiseField("noise_start_position_sd_m", "Start position error (sd)", 0.0, 0.1,
                 &Noise::start_position_sd_m),
      noiseField("noise_servo_position_sd_rad", "Servo position noise (sd)", 0.0, 0.1,
                 &Noise::servo_position_sd_rad),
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
