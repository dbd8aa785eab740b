#pragma once

#include "engine/core/config_field.h"
#include "engine/eval/evaluation.h"

namespace dyret {

/// Where an evaluation walks, described once (the surface, a preset name or a file, is not a
/// table field): the supply voltage, the rough ground's seed, whether raw samples are kept. The
/// simulation's own settings are simFields(), under `sim`.
const ConfigFields<EvaluationEnvironment>& environmentFields();
/// The field with this key; it must exist (a programming error otherwise).
const ConfigField<EvaluationEnvironment>& environmentField(std::string_view key);

}  // namespace dyret
