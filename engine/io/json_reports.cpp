#include "engine/io/json_reports.h"

#include <nlohmann/json.hpp>

#include "engine/core/angles.h"
#include "engine/eval/environment_fields.h"
#include "engine/io/field_json.h"
#include "engine/sim/sim_fields.h"

namespace dyret {

std::string environmentJson(const EvaluationEnvironment& environment, const std::string& protocol) {
  nlohmann::json json = io_detail::fieldsJson(environmentFields(), environment);
  json["surface"] = environment.surface.name;
  json["sim"] = io_detail::fieldsJson(simFields(), environment.sim);
  json["protocol"] = protocol;
  return json.dump();
}

namespace {

using Json = nlohmann::ordered_json;

const char* jointTypeName(Joint::Type type) {
  switch (type) {
    case Joint::Type::kFixed:
      return "fixed";
    case Joint::Type::kRevolute:
      return "revolute";
    case Joint::Type::kContinuous:
      return "continuous";
    case Joint::Type::kPrismatic:
      return "prismatic";
    case Joint::Type::kOther:
      return "other";
  }
  return "other";
}

}  // namespace

std::string ikResultJson(const IkResult& result) {
  Json json;
  json["reachable"] = result.reachable();
  if (result.reachable()) {
    json["coxa_rad"] = result.angles.coxa_rad;
    json["femur_rad"] = result.angles.femur_rad;
    json["tibia_rad"] = result.angles.tibia_rad;
    json["within_joint_limits"] = result.withinLimits();
  } else {
    json["reason"] = std::string(ikStatusName(result.status));
  }
  return json.dump();
}

std::string robotModelJson(const RobotModel& model, const Morphology& morphology,
                           const std::string& source) {
  Json json;
  json["name"] = model.name();
  json["source"] = source;
  json["total_mass_kg"] = model.totalMassKg();
  json["links"] = model.links().size();
  Json legs = Json::array();
  for (const auto& leg : model.legs()) {
    const auto ext = morphology.leg(leg.leg);
    const auto name = [&](int joint) { return joint >= 0 ? model.joints()[joint].name : ""; };
    Json entry;
    entry["leg"] = std::string(legCode(leg.leg));
    entry["hip_position_mm"] = {1000 * leg.hip_position_m.x(), 1000 * leg.hip_position_m.y(),
                                1000 * leg.hip_position_m.z()};
    entry["joints"] = {{"coxa", name(leg.coxa_joint)},
                       {"femur", name(leg.femur_joint)},
                       {"tibia", name(leg.tibia_joint)},
                       {"femur_extension", name(leg.femur_extension_joint)},
                       {"tibia_extension", name(leg.tibia_extension_joint)}};
    entry["femur_extension_mm"] = ext.femur_mm;
    entry["tibia_extension_mm"] = ext.tibia_mm;
    entry["femur_extension_range_mm"] = {leg.femur_extension.min_mm, leg.femur_extension.max_mm};
    entry["tibia_extension_range_mm"] = {leg.tibia_extension.min_mm, leg.tibia_extension.max_mm};
    entry["coxa_offset_mm"] = leg.lengths.coxa_offset_mm;
    entry["femur_mm"] = leg.lengths.femur_mm + ext.femur_mm;
    entry["tibia_mm"] = leg.lengths.tibia_mm + ext.tibia_mm;
    entry["foot_radius_mm"] = 1000 * leg.foot_radius_m;
    legs.push_back(entry);
  }
  json["legs"] = legs;
  Json joints = Json::array();
  for (const auto& joint : model.joints()) {
    Json entry;
    entry["name"] = joint.name;
    entry["type"] = jointTypeName(joint.type);
    entry["parent"] = model.links()[joint.parent_link].name;
    entry["child"] = model.links()[joint.child_link].name;
    if (joint.type != Joint::Type::kFixed) {
      entry["lower"] = joint.lower;
      entry["upper"] = joint.upper;
      entry["effort"] = joint.effort;
      entry["velocity"] = joint.velocity;
    }
    joints.push_back(entry);
  }
  json["joints"] = joints;
  return json.dump(2);
}

std::string gaitAnalysisJson(const GaitAnalysis& a) {
  Json json;
  json["theoretical_speed_m_per_min"] = a.theoretical_speed_m_per_min;
  json["stance_speed_m_per_min"] = a.stance_speed_m_per_min;
  json["speed_cap_m_per_min"] = a.speed_cap_m_per_min;
  json["within_speed_cap"] = a.within_speed_cap;
  json["reachable"] = a.reachable;
  json["unreachable_samples"] = a.unreachable_samples;
  if (a.first_unreachable) {
    const auto& u = *a.first_unreachable;
    json["first_unreachable"] = {{"leg", std::string(legCode(u.leg))},
                                 {"gait_phase", u.gait_phase},
                                 {"target_mm", {u.target_mm.x(), u.target_mm.y(), u.target_mm.z()}},
                                 {"reason", std::string(ikStatusName(u.status))}};
  }
  json["within_joint_limits"] = a.within_joint_limits;
  json["joint_limit_samples"] = a.joint_limit_samples;
  json["voltage_v"] = a.voltage_v;
  json["samples"] = a.samples;
  const char* names[3] = {"coxa", "femur", "tibia"};
  Json joints = Json::object();
  for (int j = 0; j < 3; ++j) {
    joints[names[j]] = {{"peak_rpm", a.peak_rpm[j]},
                        {"peak_abs_angle_rad", a.peak_abs_angle_rad[j]},
                        {"servo_limit_rpm", a.servo_limit_rpm[j]},
                        {"guideline_rpm", a.guideline_rpm}};
  }
  json["joints"] = joints;
  json["within_guideline"] = a.within_guideline;
  json["within_servo_limits"] = a.within_servo_limits;
  json["feasible"] = a.feasible();
  return json.dump(2);
}

std::string evaluationResultJson(const EvaluationResult& r) {
  Json json;
  json["status"] = std::string(statusName(r.status));
  json["ended_by"] = std::string(walkEndName(r.ended_by));
  json["speed_m_per_min"] = r.speed_m_per_min;
  json["stability"] = r.stability;
  json["cost_of_transport"] = r.cost_of_transport ? Json(*r.cost_of_transport) : Json(nullptr);
  json["distance_m"] = r.distance_m;
  json["duration_s"] = r.duration_s;
  json["energy_j"] = r.energy_j;
  json["max_tilt_rad"] = r.max_tilt_rad;
  json["sim_steps"] = r.sim_steps;
  json["solver_iterations"] = r.solver_iterations;
  json["skipped_periods"] = r.skipped_periods;
  json["wall_s"] = r.wall_s;
  json["reason"] = r.reason;
  if (r.terrain_roughness_mse_mm2) {
    json["terrain_roughness_mse_mm2"] = *r.terrain_roughness_mse_mm2;
    json["terrain_hardness"] = r.terrain_hardness.value_or(0.0);
  }
  Json walks = Json::array();
  for (const auto& w : r.walks) {
    Json walk = {{"direction", w.direction == WalkDirection::kForward ? "forward" : "reverse"},
                 {"ended_by", std::string(walkEndName(w.ended_by))},
                 {"distance_m", w.distance_m},
                 {"duration_s", w.duration_s},
                 {"speed_m_per_min", w.speed_m_per_min},
                 {"stability", w.stability},
                 {"energy_j", w.energy_j},
                 {"max_tilt_rad", w.max_tilt_rad}};
    if (w.terrain) {
      walk["terrain"] = {{"frames", w.terrain->frames},
                         {"frames_counted", w.terrain->frames_counted},
                         {"roughness_mse_mm2", w.terrain->roughness_mse_mm2},
                         {"hardness_readings", w.terrain->hardness_readings},
                         {"hardness", w.terrain->hardness}};
    }
    walks.push_back(walk);
  }
  json["walks"] = walks;
  return json.dump(2);
}

std::string simulationBenchmarkJson(const SimulationBenchmark& b) {
  Json json;
  json["physics_step_s"] = b.physics_step_s;
  json["real_time_factor_median"] = b.real_time_factor_median;
  json["real_time_factor_min"] = b.real_time_factor_min;
  json["steps_per_s_median"] = b.steps_per_s_median;
  json["steps_per_s_min"] = b.steps_per_s_min;
  json["evaluations_per_s_1_thread"] = b.evaluations_per_s_1_thread;
  json["evaluations_per_s_2_threads"] = b.evaluations_per_s_2_threads;
  json["thread_scaling"] = b.thread_scaling;
  json["fidelity_speed_rel_err"] = b.fidelity_speed_rel_err;
  json["fidelity_stability_rel_err"] = b.fidelity_stability_rel_err;
  json["default_step_speed_m_per_min"] = b.default_step_speed_m_per_min;
  json["fine_step_speed_m_per_min"] = b.fine_step_speed_m_per_min;
  json["default_step_stability"] = b.default_step_stability;
  json["fine_step_stability"] = b.fine_step_stability;
  json["rss_growth_rel"] = b.rss_growth_rel;
  json["memory_evaluations"] = b.memory_evaluations;
  return json.dump(2);
}

std::string runReportJson(const RunReport& r) {
  const auto individual = [&r](const ReportIndividual& ind) {
    Json objectives = Json::object();
    for (std::size_t k = 0; k < r.objectives.size() && k < ind.objectives.size(); ++k) {
      objectives[r.objectives[k].name] = ind.objectives[k];
    }
    return Json{{"id", ind.id},
                {"generation", ind.generation},
                {"objectives", objectives},
                {"genes", ind.genes}};
  };
  Json json;
  json["run"] = r.path;
  json["problem"] = r.problem;
  json["objectives"] = Json::array();
  for (const auto& o : r.objectives) {
    json["objectives"].push_back({{"name", o.name}, {"goal", o.maximise ? "max" : "min"}});
  }
  json["reference"] = r.reference;
  json["gene_names"] = r.gene_names;
  json["generations_planned"] = r.generations_planned;
  json["finished"] = r.finished;
  json["generations"] = Json::array();
  for (const auto& g : r.generations) {
    Json population = Json::array();
    for (const auto& ind : g.population) {
      population.push_back(individual(ind));
    }
    json["generations"].push_back({{"index", g.index},
                                   {"evaluations", g.evaluations},
                                   {"hypervolume", g.hypervolume},
                                   {"population", population}});
  }
  json["final_hypervolume"] = r.final_hypervolume;
  json["front"] = Json::array();
  for (const auto& ind : r.front) {
    json["front"].push_back(individual(ind));
  }
  json["best"] = Json::object();
  for (std::size_t k = 0; k < r.best.size(); ++k) {
    json["best"][r.objectives[k].name] = individual(r.best[k]);
  }
  json["evaluations"] = r.evaluations.size();
  json["retries"] = r.retries;
  json["discarded"] = r.discarded;
  json["scored_worst"] = r.scored_worst;
  return json.dump(2);
}

}  // namespace dyret
