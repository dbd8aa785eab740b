#pragma once

#include "engine/core/config_field.h"
#include "engine/evo/experiment.h"
#include "engine/evo/nsga2.h"

namespace dyret {

/// The scalar fields of an experiment config, in the order the reader reads them (the problem
/// first: other defaults depend on it). Lists and sections (objectives, surface,
/// fixed_morphology, ground_height_mm, evaluations, variation, policy, reference,
/// order_by_morphology) are read by hand.
const ConfigFields<ExperimentConfig>& experimentFields();
/// The fields of the `variation:` section (also the NSGA-II state's saved config).
const ConfigFields<VariationConfig>& variationFields();
/// The fields of the `policy:` section.
const ConfigFields<FailurePolicy>& policyFields();

/// What a config that gives nothing but its problem means: the defaults of every field.
ExperimentConfig experimentDefaults(bool test_problem);
VariationConfig variationDefaults(bool test_problem);

}  // namespace dyret
