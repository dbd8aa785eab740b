#pragma once

#include "engine/hw/operator.h"

namespace dyret::cli {

/// The operator at the terminal: prompts on stderr, answers on stdin. End of input stops the run
/// (it stays resumable).
class TerminalOperator : public hw::Operator {
 public:
  void show(const std::string& step, const std::string& instruction) override;
  bool ready(const std::string& what) override;
  hw::FallChoice afterFall(const std::string& what, int falls) override;
  hw::ProblemChoice afterProblem(const std::string& what) override;
  std::optional<double> measuredDistanceM(const std::string& what) override;
};

}  // namespace dyret::cli
