#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/eval/evaluation.h"

namespace dyret {

/// How genes in [0, 1] become a DyRET candidate.
///
/// High-level controller (thesis P3 ranges): step length 5-300 mm, step height 25-75 mm,
/// smoothing 0-50 mm, frequency 0.2-2 Hz, lift duration 0.05-0.2, wag phase -0.2..0.2, wag
/// amplitudes 0-50 mm (8 genes), then femur 0-25 mm and tibia 0-95 mm.
/// Variable-complexity controller: lift duration, frequency (0.25-1 Hz, linear), wag phase, wag
/// x, wag y, the two ground points, three air points x/y/z (16 genes, decoded through the
/// complexity map at the configured complexity), then femur 0-50 mm and tibia 0-95 mm.
/// Morphology genes: none (fixed morphology), one pair for all legs, or front and rear pairs.
struct DyretGenome {
  enum class Controller { kHighLevel, kVariableComplexity };
  enum class MorphologyGenes { kNone, kUniform, kFrontRear };
  Controller controller{Controller::kHighLevel};
  double complexity{0.5};
  MorphologyGenes morphology_genes{MorphologyGenes::kUniform};
  Morphology fixed_morphology;  ///< used when there are no morphology genes
  GroundHeightRule ground;
  double rear_leg_offset_mm{0.0};  ///< the robot revision's (ControllerRules)
  std::optional<double> fixed_lift_duration;  ///< the robot revision's (ControllerRules)
  /// The robot revision's leg-length ranges: a morphology gene spans the controller's range
  /// (femur 0-25 or 0-50 mm, tibia 0-95 mm) cut to these.
  MorphologyLimits limits;
  bool operator==(const DyretGenome&) const = default;

  int geneCount() const;
  int gaitGeneCount() const;
  Candidate decode(const std::vector<double>& genes) const;
  /// Names of the genes (for reports and distributions).
  std::vector<std::string> geneNames() const;
  /// Each gene's value in its own unit (the name's: mm, Hz, periods) as the decoded candidate
  /// has it; nullopt for a gene that is no single parameter (the variable-complexity
  /// controller's ground and air genes pass through the complexity map).
  std::vector<std::optional<double>> geneValues(const std::vector<double>& genes) const;
  /// The high-level controller's cap: step length x frequency <= 10 m/min.
  bool withinSpeedCap(const std::vector<double>& genes) const;
};

/// The thesis' P4 rule: population 8 at complexity 0 to 64 at 1, linear, rounded to a power of 2.
int populationForComplexity(double complexity);

}  // namespace dyret
