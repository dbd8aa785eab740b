#pragma once

// Every value that crosses the workbench's threads in a queued signal, declared here and only
// here (Qt 5 needs the declaration and a qRegisterMetaType call before the first such signal:
// registerWorkbenchMetaTypes(), called by the main window and by each dock that has a worker).
#include <QMetaType>

#include "app/workbench/campaign_snapshot.h"
#include "app/workbench/run_file_summary.h"
#include "engine/adaptation/adaptation_loop.h"
#include "engine/eval/live_readout.h"
#include "engine/gait/gait_params.h"
#include "engine/model/morphology.h"
#include "engine/sim/scene_snapshot.h"
#include "engine/sim/surface.h"
#include "widgets/plot_data.h"

Q_DECLARE_METATYPE(dyret::SceneSnapshot)
Q_DECLARE_METATYPE(dyret::LiveReadout)
Q_DECLARE_METATYPE(dyret::GaitParams)
Q_DECLARE_METATYPE(dyret::Morphology)
Q_DECLARE_METATYPE(dyret::Surface)
Q_DECLARE_METATYPE(dyret::PlotData)
Q_DECLARE_METATYPE(dyret::RunFileSummary)
Q_DECLARE_METATYPE(dyret::CampaignSnapshot)
Q_DECLARE_METATYPE(dyret::AdaptationIteration)

namespace dyret {
/// Registers every type above (idempotent).
void registerWorkbenchMetaTypes();
}  // namespace dyret
