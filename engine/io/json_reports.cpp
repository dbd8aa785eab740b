#include "engine/io/json_reports.h"

#include <nlohmann/json.hpp>

#include "engine/core/angles.h"

namespace dyret {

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

}  // namespace dyret
