#pragma once

#include <map>
#include <optional>
#include <string>

#include "engine/eval/evaluation.h"

namespace dyret {

/// What a calibration sets on one surface (the rest of the surface stays as its preset says).
struct SurfaceCalibration {
  std::optional<double> friction;
  std::optional<double> contact_stiffness_n_per_m;
  bool operator==(const SurfaceCalibration&) const = default;
};

/// Simulation parameters fitted to measured walks (a `dyret-calibration/1` file, written by
/// `dyret-cli calibrate`), applied on top of a surface and the simulation settings.
struct Calibration {
  std::string robot;      ///< the revision it was fitted on
  std::string fitted_on;  ///< the measurements file
  std::map<std::string, SurfaceCalibration> surfaces;  ///< by surface name
  std::optional<double> servo_backlash_rad;
  std::optional<double> servo_friction_nm;  ///< the gear trains' Coulomb friction
  /// Fitted with the servos' rotor inertia in the joints (SimConfig::servo_rotor_inertia): the
  /// calibration is for that model, and applying it turns it on.
  std::optional<bool> servo_rotor_inertia;
  bool operator==(const Calibration&) const = default;
};

/// Sets what the calibration names for this surface (matched by name); others are unchanged.
void applyCalibration(const Calibration& calibration, Surface& surface);
void applyCalibration(const Calibration& calibration, SimConfig& sim);
/// Both, on an environment's surface and simulation settings.
void applyCalibration(const Calibration& calibration, EvaluationEnvironment& environment);

}  // namespace dyret
