// Helpers shared by the dyret-cli commands: argument parsing with exit-code-2 errors.
#pragma once

#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <string>

#include "engine/core/config_field.h"
#include "engine/core/format.h"
#include "engine/io/gait_file.h"
#include "engine/model/morphology.h"
#include "engine/sim/physics_engine.h"
#include "engine/store/run_store.h"

namespace dyret::cli {

/// Refuses an empty value ("--morphology ''" is a mistake, not "the file's").
CLI::Validator nonEmpty();

/// "X,Y,Z" as three finite numbers. @throws ConfigError naming the option.
Eigen::Vector3d parseVector3(const std::string& text, const std::string& option_name);

/// A finite number within [min, max]. @throws ConfigError naming the option.
void checkRange(double value, double min, double max, const std::string& option_name,
                const std::string& unit);

/// The help of an option that sets a described field: "<label> (<unit>, <min>..<max>)".
template <typename Config>
std::string fieldHelp(const ConfigField<Config>& field) {
  return field.label + " (" + (field.unit.empty() ? "" : field.unit + ", ") +
         formatNumber(field.min) + ".." + formatNumber(field.max) + ")";
}
/// The value of an option that sets a described field, within its range.
template <typename Config>
void checkField(double value, const ConfigField<Config>& field, const std::string& option_name) {
  checkRange(value, field.min, field.max, option_name, field.unit);
}

/// The bundled robot's morphology limits (50 / 95 mm).
MorphologyLimits dyretLimits();

/// A --to value: yaml, json or dyret-ros. @throws ConfigError naming --to.
GaitFormat requireGaitFormat(const std::string& text);

/// Help for --rotor-inertia.
inline constexpr const char* kRotorInertiaHelp =
    "the servos' rotors in the joints (0.012 kg m^2 an MX-64, 0.027 an MX-106, identified; off by "
    "default): walks that converge with the time step";
/// Help for --physics.
inline constexpr const char* kPhysicsHelp =
    "physics engine: bullet (the default) or mujoco (where the build has it)";
/// A --physics value. @throws ConfigError naming the option when it is no engine or one this
/// build has not.
PhysicsEngine requirePhysicsOption(const std::string& text, const std::string& option_name);

/// An individual of a run. @throws ConfigError naming --individual when the run has none.
StoredIndividual requireIndividual(const RunStore& store, const std::string& run, std::int64_t id);

}  // namespace dyret::cli
