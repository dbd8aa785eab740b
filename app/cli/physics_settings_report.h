#pragma once

#include <nlohmann/json.hpp>

#include "engine/eval/physics_settings_comparison.h"

namespace dyret::cli {

/// `bench --physics-settings` output: the settings table as text (stdout) or JSON.
void printPhysicsSettings(const PhysicsSettingsComparison& table);
nlohmann::ordered_json physicsSettingsJson(const PhysicsSettingsComparison& table);

/// A difference's 95 % upper bound as "<4.1%", with " *" when the seeds show the two apart; "-"
/// with one seed (no interval). Both tables that compare seeded walks print it.
std::string upperBoundText(const SeededDifference& difference);
/// The same difference as JSON: rel_err, rel_err_upper95 (null without an interval), apart.
nlohmann::ordered_json seededDifferenceJson(const SeededDifference& difference);

}  // namespace dyret::cli
