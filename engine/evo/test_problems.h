#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/evo/objectives_space.h"

namespace dyret {

/// Benchmark problems to check the optimiser apart from the robot: ZDT1, ZDT2, ZDT3 (two
/// objectives, minimised) and DTLZ2 (three objectives, minimised); genes in [0, 1].
class TestProblem {
 public:
  enum class Kind { kZdt1, kZdt2, kZdt3, kDtlz2 };

  /// @param genes number of variables (0: the usual 30 for ZDT, 12 for DTLZ2)
  TestProblem(Kind kind, int genes = 0);
  static std::optional<TestProblem> named(const std::string& name, int genes = 0);

  const std::string& name() const { return name_; }
  int geneCount() const { return genes_; }
  std::vector<ObjectiveSpec> objectives() const;
  std::vector<double> evaluate(const std::vector<double>& genes) const;
  /// The usual hypervolume reference (objective space, as minimised values).
  std::vector<double> defaultReference() const;

 private:
  Kind kind_;
  int genes_;
  std::string name_;
};

}  // namespace dyret
