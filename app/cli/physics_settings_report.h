#pragma once

#include <nlohmann/json.hpp>

#include "engine/eval/physics_settings_comparison.h"

namespace dyret::cli {

/// `bench --physics-settings` output: the settings table as text (stdout) or JSON.
void printPhysicsSettings(const PhysicsSettingsComparison& table);
nlohmann::ordered_json physicsSettingsJson(const PhysicsSettingsComparison& table);

}  // namespace dyret::cli
