#include "engine/evo/dyret_genome.h"

#include <algorithm>
#include <cmath>

#include "engine/core/demand.h"
#include "engine/gait/complexity_map.h"
#include "engine/gait/gait_fields.h"

namespace dyret {

namespace {
constexpr double kHighLevelFemurMaxMm = 25.0;  // P3's femur range
constexpr double kVariableComplexityFemurMaxMm = 50.0;
constexpr double kTibiaMaxMm = 95.0;
}  // namespace

int DyretGenome::gaitGeneCount() const {
  return controller == Controller::kHighLevel ? 8 : 16;
}

int DyretGenome::geneCount() const {
  const int morphology = morphology_genes == MorphologyGenes::kNone
                             ? 0
                             : (morphology_genes == MorphologyGenes::kUniform ? 2 : 4);
  return gaitGeneCount() + morphology;
}

std::vector<std::string> DyretGenome::geneNames() const {
  std::vector<std::string> names;
  if (controller == Controller::kHighLevel) {
    names = {"step_length_mm", "step_height_mm", "step_smoothing_mm",  "frequency_hz",
             "lift_duration",  "wag_phase",      "wag_amplitude_x_mm", "wag_amplitude_y_mm"};
  } else {
    names = {"lift_duration",      "frequency_hz",  "wag_phase",     "wag_amplitude_x_mm",
             "wag_amplitude_y_mm", "ground_a_y_mm", "ground_b_y_mm", "air1_x_mm",
             "air1_y_mm",          "air1_z_mm",     "air2_x_mm",     "air2_y_mm",
             "air2_z_mm",          "air3_x_mm",     "air3_y_mm",     "air3_z_mm"};
  }
  if (morphology_genes == MorphologyGenes::kUniform) {
    names.insert(names.end(), {"femur_extension_mm", "tibia_extension_mm"});
  } else if (morphology_genes == MorphologyGenes::kFrontRear) {
    names.insert(names.end(), {"front_femur_extension_mm", "front_tibia_extension_mm",
                               "rear_femur_extension_mm", "rear_tibia_extension_mm"});
  }
  return names;
}

std::vector<std::optional<double>> DyretGenome::geneValues(const std::vector<double>& genes) const {
  const Candidate candidate = decode(genes);
  const std::vector<std::string> names = geneNames();
  const auto& fields = gaitFields(candidate.gait);
  std::vector<std::optional<double>> values(names.size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string& name = names[i];
    const bool rear = name.rfind("rear_", 0) == 0;
    const LegExtension& leg = candidate.morphology.leg(rear ? Leg::kBackLeft : Leg::kFrontLeft);
    if (name.find("femur_extension_mm") != std::string::npos) {
      values[i] = leg.femur_mm;
      continue;
    }
    if (name.find("tibia_extension_mm") != std::string::npos) {
      values[i] = leg.tibia_mm;
      continue;
    }
    for (std::size_t f = 0; f < fields.size(); ++f) {
      if (fields[f].component < 0 && fields[f].key == name) {
        values[i] = gaitFieldValue(candidate.gait, f);
      }
    }
  }
  return values;
}

Candidate DyretGenome::decode(const std::vector<double>& raw) const {
  DYRET_DEMAND(static_cast<int>(raw.size()) == geneCount());
  std::vector<double> g(raw.size());
  std::transform(raw.begin(), raw.end(), g.begin(),
                 [](double v) { return std::clamp(v, 0.0, 1.0); });
  Candidate candidate;
  candidate.ground = ground;
  candidate.rear_leg_offset_mm = rear_leg_offset_mm;
  candidate.fixed_lift_duration = fixed_lift_duration;
  double femur_max = kHighLevelFemurMaxMm;
  if (controller == Controller::kHighLevel) {
    HighLevelGait gait;
    gait.step_length_mm = 5.0 + 295.0 * g[0];
    gait.step_height_mm = 25.0 + 50.0 * g[1];
    gait.step_smoothing_mm = 50.0 * g[2];
    gait.frequency_hz = 0.2 + 1.8 * g[3];
    gait.lift_duration = 0.05 + 0.15 * g[4];
    gait.wag_phase = -0.2 + 0.4 * g[5];
    gait.wag_amplitude_x_mm = 50.0 * g[6];
    gait.wag_amplitude_y_mm = 50.0 * g[7];
    candidate.gait = gait;
  } else {
    using namespace complexity_ranges;
    const double c = complexity;
    VariableComplexityGait gait;
    gait.lift_duration = decodeWithComplexity(kLiftDuration, c, g[0]);
    gait.frequency_hz = kFrequencyMinHz + (kFrequencyMaxHz - kFrequencyMinHz) * g[1];
    gait.wag_phase = decodeWithComplexity(kWagPhase, c, g[2]);
    gait.wag_amplitude_x_mm = decodeWithComplexity(kWagAmplitude, c, g[3]);
    gait.wag_amplitude_y_mm = decodeWithComplexity(kWagAmplitude, c, g[4]);
    // The larger ground gene is the front point, as the robot's experiment code.
    gait.ground_front_y_mm = decodeWithComplexity(kGroundFrontY, c, std::max(g[5], g[6]));
    gait.ground_back_y_mm = decodeWithComplexity(kGroundBackY, c, std::min(g[5], g[6]));
    gait.air1_mm = {decodeWithComplexity(kAirX, c, g[7]), decodeWithComplexity(kAir1Y, c, g[8]),
                    decodeWithComplexity(kAir1Z, c, g[9])};
    gait.air2_mm = {decodeWithComplexity(kAirX, c, g[10]), decodeWithComplexity(kAir2Y, c, g[11]),
                    decodeWithComplexity(kAir2Z, c, g[12])};
    gait.air3_mm = {decodeWithComplexity(kAirX, c, g[13]), decodeWithComplexity(kAir3Y, c, g[14]),
                    decodeWithComplexity(kAir3Z, c, g[15])};
    candidate.gait = gait;
    femur_max = kVariableComplexityFemurMaxMm;
  }
  const int m = gaitGeneCount();
  femur_max = std::min(femur_max, limits.femur.max_mm);
  const double tibia_max = std::min(kTibiaMaxMm, limits.tibia.max_mm);
  switch (morphology_genes) {
    case MorphologyGenes::kNone:
      candidate.morphology = fixed_morphology;
      break;
    case MorphologyGenes::kUniform:
      candidate.morphology = Morphology::uniform(femur_max * g[m], tibia_max * g[m + 1], limits);
      break;
    case MorphologyGenes::kFrontRear: {
      const LegExtension front{femur_max * g[m], tibia_max * g[m + 1]};
      const LegExtension rear{femur_max * g[m + 2], tibia_max * g[m + 3]};
      candidate.morphology = Morphology::perLeg({front, front, rear, rear}, limits);
      break;
    }
  }
  return candidate;
}

bool DyretGenome::withinSpeedCap(const std::vector<double>& genes) const {
  if (controller != Controller::kHighLevel) {
    return true;
  }
  return theoreticalSpeedMPerMin(decode(genes).gait) <= kTheoreticalSpeedCapMPerMin;
}

int populationForComplexity(double complexity) {
  const double linear = 8.0 + (64.0 - 8.0) * std::clamp(complexity, 0.0, 1.0);
  // Nearest power of two (in log space).
  const double exponent = std::round(std::log2(linear));
  return static_cast<int>(std::lround(std::pow(2.0, exponent)));
}

}  // namespace dyret
