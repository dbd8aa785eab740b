#pragma once

#include <atomic>
#include <memory>

#include "engine/evo/evaluation_backend.h"
#include "engine/evo/experiment.h"
#include "engine/hw/supervisor.h"

namespace dyret::hw {

/// Evolution on a robot: each request is one supervised evaluation, one after the other (there
/// is one robot). Leg-length changes are slow, so the run orders evaluations to keep them small.
class RobotEvaluationBackend : public EvaluationBackend {
 public:
  RobotEvaluationBackend(const ExperimentConfig& config, Supervisor& supervisor, std::string name)
      : config_(config), supervisor_(supervisor), name_(std::move(name)) {}

  std::string name() const override { return name_; }
  bool reconfigurationIsSlow() const override { return true; }
  void evaluate(const std::vector<EvaluationRequest>& requests,
                const std::function<void(std::size_t, const EvaluationOutcome&)>& done) override;

 private:
  const ExperimentConfig& config_;
  Supervisor& supervisor_;
  std::string name_;
};

}  // namespace dyret::hw
