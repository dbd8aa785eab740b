#include "engine/hw/hardware_backend.h"

#include <chrono>

namespace dyret::hw {

void RobotEvaluationBackend::evaluate(
    const std::vector<EvaluationRequest>& requests,
    const std::function<void(std::size_t, const EvaluationOutcome&)>& done) {
  for (std::size_t i = 0; i < requests.size(); ++i) {
    const auto start = std::chrono::steady_clock::now();
    const Candidate candidate = config_.genome.decode(requests[i].genes);
    int attempts = 0;
    const EvaluationResult result =
        supervisor_.evaluate(candidate, requests[i].individual_id, &attempts);
    EvaluationOutcome outcome;
    outcome.status = result.status;
    outcome.reason = result.reason;
    outcome.objectives = dyretObjectives(result, config_);
    outcome.wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    outcome.measurements = {{"speed_m_per_min", result.speed_m_per_min},
                            {"stability", result.stability},
                            {"distance_m", result.distance_m},
                            {"duration_s", result.duration_s},
                            {"energy_j", result.energy_j},
                            {"max_tilt_rad", result.max_tilt_rad},
                            {"attempts", double(attempts)}};
    if (result.cost_of_transport) {
      outcome.measurements["cost_of_transport"] = *result.cost_of_transport;
    }
    done(i, outcome);
  }
}

}  // namespace dyret::hw
