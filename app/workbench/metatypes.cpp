#include "app/workbench/metatypes.h"

namespace dyret {

void registerWorkbenchMetaTypes() {
  qRegisterMetaType<SceneSnapshot>();
  qRegisterMetaType<LiveReadout>();
  qRegisterMetaType<GaitParams>();
  qRegisterMetaType<Morphology>();
  qRegisterMetaType<Surface>();
  qRegisterMetaType<PlotData>();
  qRegisterMetaType<RunFileSummary>();
  qRegisterMetaType<CampaignSnapshot>();
  qRegisterMetaType<AdaptationIteration>();
}

}  // namespace dyret
