#pragma once

#include "engine/eval/robot_backend.h"
#include "engine/model/robot_model.h"
#include "engine/sim/scene_snapshot.h"

namespace dyret::hw {

/// The robot as its sensors see it, for the 3D view: the measured leg lengths and servo angles,
/// the body tilted by the IMU's roll and pitch, standing on flat ground at the pose stream's x, y
/// (the origin without one).
SceneSnapshot sceneOfReading(const RobotModel& model, const RobotReading& reading);

}  // namespace dyret::hw
