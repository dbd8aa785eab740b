#include "engine/eval/calibration.h"

namespace dyret {

void applyCalibration(const Calibration& calibration, Surface& surface) {
  const auto found = calibration.surfaces.find(surface.name);
  if (found == calibration.surfaces.end()) {
    return;
  }
  if (found->second.friction) {
    surface.friction = *found->second.friction;
  }
  if (found->second.contact_stiffness_n_per_m) {
    surface.contact_stiffness_n_per_m = *found->second.contact_stiffness_n_per_m;
  }
}

void applyCalibration(const Calibration& calibration, SimConfig& sim) {
  if (calibration.servo_backlash_rad) {
    sim.servo_backlash_rad = *calibration.servo_backlash_rad;
  }
  if (calibration.servo_friction_nm) {
    sim.servo_friction_nm = *calibration.servo_friction_nm;
  }
  if (calibration.servo_rotor_inertia) {
    sim.servo_rotor_inertia = *calibration.servo_rotor_inertia;
  }
}

void applyCalibration(const Calibration& calibration, EvaluationEnvironment& environment) {
  applyCalibration(calibration, environment.surface);
  applyCalibration(calibration, environment.sim);
}

}  // namespace dyret
