#include "engine/evo/test_problems.h"

#include <cmath>

#include "engine/core/angles.h"

namespace dyret {

TestProblem::TestProblem(Kind kind, int genes) : kind_(kind) {
  switch (kind) {
    case Kind::kZdt1:
      name_ = "zdt1";
      break;
    case Kind::kZdt2:
      name_ = "zdt2";
      break;
    case Kind::kZdt3:
      name_ = "zdt3";
      break;
    case Kind::kDtlz2:
      name_ = "dtlz2";
      break;
  }
  genes_ = genes > 0 ? genes : (kind == Kind::kDtlz2 ? 12 : 30);
}

std::optional<TestProblem> TestProblem::named(const std::string& name, int genes) {
  if (name == "zdt1")
    return TestProblem(Kind::kZdt1, genes);
  if (name == "zdt2")
    return TestProblem(Kind::kZdt2, genes);
  if (name == "zdt3")
    return TestProblem(Kind::kZdt3, genes);
  if (name == "dtlz2")
    return TestProblem(Kind::kDtlz2, genes);
  return std::nullopt;
}

std::vector<ObjectiveSpec> TestProblem::objectives() const {
  if (kind_ == Kind::kDtlz2) {
    return {{"f1", false}, {"f2", false}, {"f3", false}};
  }
  return {{"f1", false}, {"f2", false}};
}

std::vector<double> TestProblem::defaultReference() const {
  if (kind_ == Kind::kDtlz2) {
    return {1.1, 1.1, 1.1};
  }
  return {1.0, 1.0};
}

std::vector<double> TestProblem::evaluate(const std::vector<double>& x) const {
  const int n = static_cast<int>(x.size());
  if (kind_ == Kind::kDtlz2) {
    double g = 0.0;
    for (int i = 2; i < n; ++i) {
      g += (x[i] - 0.5) * (x[i] - 0.5);
    }
    const double a = x[0] * kPi / 2;
    const double b = x[1] * kPi / 2;
    return {(1 + g) * std::cos(a) * std::cos(b), (1 + g) * std::cos(a) * std::sin(b),
            (1 + g) * std::sin(a)};
  }
  double sum = 0.0;
  for (int i = 1; i < n; ++i) {
    sum += x[i];
  }
  const double g = 1.0 + 9.0 * sum / (n - 1);
  const double f1 = x[0];
  const double r = f1 / g;
  switch (kind_) {
    case Kind::kZdt1:
      return {f1, g * (1.0 - std::sqrt(r))};
    case Kind::kZdt2:
      return {f1, g * (1.0 - r * r)};
    default:
      return {f1, g * (1.0 - std::sqrt(r) - r * std::sin(10.0 * kPi * f1))};
  }
}

}  // namespace dyret
