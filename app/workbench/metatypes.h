#pragma once

// Engine values that cross threads in queued signals (Qt 5 needs the declaration here and a
// qRegisterMetaType call at start-up: registerEngineMetaTypes()).
#include <QMetaType>

#include "engine/gait/gait_params.h"
#include "engine/model/morphology.h"
#include "engine/sim/scene_snapshot.h"
#include "engine/eval/live_simulation.h"
#include "engine/sim/surface.h"

Q_DECLARE_METATYPE(dyret::SceneSnapshot)
Q_DECLARE_METATYPE(dyret::LiveReadout)
Q_DECLARE_METATYPE(dyret::GaitParams)
Q_DECLARE_METATYPE(dyret::Morphology)
Q_DECLARE_METATYPE(dyret::Surface)

namespace dyret {
void registerEngineMetaTypes();
}
