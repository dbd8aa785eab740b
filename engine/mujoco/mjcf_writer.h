#pragma once

#include <string>
#include <utility>
#include <vector>

#include "engine/model/robot_model.h"
#include "engine/sim/rigid_bodies.h"
#include "engine/sim/sim_config.h"
#include "engine/sim/world_ground.h"

namespace dyret {

/// MuJoCo's contact parameters for a surface: friction as it is, the contact's stiffness and
/// damping (N/m, N s/m, as Bullet takes them) per unit of the mass a foot carries, since MuJoCo's
/// direct solref is an acceleration per metre; the impedance is held constant so the contact is a
/// plain spring and damper.
struct MujocoContact {
  double friction{1.0};
  double stiffness_per_kg{0.0};  ///< solref[0] = -this
  double damping_per_kg{0.0};    ///< solref[1] = -this
  double impedance{0.9};         ///< solimp's d, constant
};
/// A spring stiffer than the step resolves is damped at least enough that one implicit step
/// removes no more than half of its penetration (damping >= step x stiffness): past that,
/// MuJoCo's soft contact chatters and the feet creep. None of the bundled surfaces reaches it at
/// the default step; a 10^6 N/m, 10^3 N s/m one did (the P2 base gait walked 0.99 m/min at 4 ms,
/// 4.05 at 0.5 ms; Bullet 4.38 at both).
/// @param foot_mass_kg the mass over one foot: the robot's a quarter
/// @param time_step_s the physics step
MujocoContact mujocoContact(const Surface& surface, double foot_mass_kg, double time_step_s);

/// The lowest and the highest samples of a course's patch: a heightfield's elevations are
/// given between them.
std::pair<float, float> patchHeightRange(const CourseGround& course, const GroundPatch& patch);

/// Names the world's parts get, so the MuJoCo world finds them again after compiling.
std::string mujocoBodyName(int body);
std::string mujocoJointName(int body);
std::string mujocoGroundGeomName(int patch);
std::string mujocoHeightfieldName(int patch);
std::string mujocoExtensionName(int body);

/// The MJCF of the robot (its bodies nested as in `bodies`, a free joint at the base, a hinge
/// per servo with a motor, a slide held by an equality constraint per moving extension) and of its
/// ground (a plane, a heightfield, or a course's patches). Heightfield elevations are set after
/// compiling (MujocoWorld), the MJCF gives their sizes only.
std::string writeMjcf(const RobotModel& model, const std::vector<RigidBody>& bodies,
                      const WorldGround& ground, const SimConfig& config);

}  // namespace dyret
