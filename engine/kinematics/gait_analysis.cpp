#include "engine/kinematics/gait_analysis.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "engine/core/angles.h"
#include "engine/core/format.h"
#include "engine/gait/stance_speed.h"
#include "engine/model/servo_spec.h"

namespace dyret {

std::array<LegGeometry, 4> legGeometries(const RobotModel& model, const Morphology& morphology) {
  std::array<LegGeometry, 4> legs;
  for (Leg leg : kAllLegs) {
    legs[legIndex(leg)] = LegGeometry::fromModel(model.leg(leg).lengths, morphology.leg(leg));
  }
  return legs;
}

std::array<LegGeometry, 4> dyretLegGeometries(const Morphology& morphology) {
  std::array<LegGeometry, 4> legs;
  for (Leg leg : kAllLegs) {
    legs[legIndex(leg)] = LegGeometry::dyret(morphology.leg(leg));
  }
  return legs;
}

GaitAnalysis analyzeGait(const GaitPlanner& planner, const std::array<LegGeometry, 4>& legs,
                         double voltage_v, int samples, const LegJointLimits& limits,
                         const LegServos& servos) {
  GaitAnalysis analysis;
  analysis.samples = std::max(samples, 8);
  analysis.voltage_v = voltage_v;
  analysis.guideline_rpm = kServoSpeedGuidelineRpm;
  analysis.joint_limit_rad = std::min(std::abs(limits.lower_rad), std::abs(limits.upper_rad));
  for (int joint = 0; joint < 3; ++joint) {
    analysis.servo_limit_rpm[joint] = servos[std::size_t(joint)]->noLoadRpm(voltage_v);
  }
  analysis.theoretical_speed_m_per_min = theoreticalSpeedMPerMin(planner.gait());
  analysis.stance_speed_m_per_min = stanceSpeedMPerMin(planner);
  analysis.speed_cap_m_per_min = kTheoreticalSpeedCapMPerMin;
  analysis.within_speed_cap =
      analysis.theoretical_speed_m_per_min <= kTheoreticalSpeedCapMPerMin + 1e-9;

  const int n = analysis.samples;
  // Poses per period at the controller's rate (at least 8), and the seconds between two.
  const int poses = std::max(8, int(std::lround(kJointSpeedPoseRateHz / planner.frequencyHz())));
  const double pose_dt_s = 1.0 / (planner.frequencyHz() * poses);

  for (Leg leg : kAllLegs) {
    for (int i = 0; i < n; ++i) {
      const double phase = double(i) / n;
      const Eigen::Vector3d target = planner.footTarget(leg, phase);
      const IkResult ik = solveLegIk(leg, target, legs[legIndex(leg)], limits);
      if (ik.reachable()) {
        const double angles[3] = {ik.angles.coxa_rad, ik.angles.femur_rad, ik.angles.tibia_rad};
        for (int joint = 0; joint < 3; ++joint) {
          analysis.peak_abs_angle_rad[joint] =
              std::max(analysis.peak_abs_angle_rad[joint], std::abs(angles[joint]));
        }
        if (!ik.withinLimits()) {
          ++analysis.joint_limit_samples;
          analysis.within_joint_limits = false;
        }
      } else {
        ++analysis.unreachable_samples;
        analysis.reachable = false;
        if (!analysis.first_unreachable) {
          analysis.first_unreachable = UnreachableTarget{leg, phase, target, ik.status};
        }
      }
    }
    // Joint speed between consecutive poses where both have angles.
    std::vector<IkResult> pose(poses);
    for (int i = 0; i < poses; ++i) {
      pose[i] = solveLegIk(leg, planner.footTarget(leg, double(i) / poses), legs[legIndex(leg)],
                           limits);
    }
    auto& peaks = analysis.peak_rpm_per_leg[legIndex(leg)];
    for (int i = 0; i < poses; ++i) {
      const IkResult& a = pose[i];
      const IkResult& b = pose[(i + 1) % poses];
      if (!a.reachable() || !b.reachable()) {
        continue;
      }
      const double deltas[3] = {wrapAngle(b.angles.coxa_rad - a.angles.coxa_rad),
                                wrapAngle(b.angles.femur_rad - a.angles.femur_rad),
                                wrapAngle(b.angles.tibia_rad - a.angles.tibia_rad)};
      for (int joint = 0; joint < 3; ++joint) {
        peaks[joint] =
            std::max(peaks[joint], radPerSecToRpm(std::abs(deltas[joint]) / pose_dt_s));
      }
    }
    for (int joint = 0; joint < 3; ++joint) {
      analysis.peak_rpm[joint] = std::max(analysis.peak_rpm[joint], peaks[joint]);
    }
  }
  for (int joint = 0; joint < 3; ++joint) {
    analysis.within_guideline &= analysis.peak_rpm[joint] <= analysis.guideline_rpm;
    analysis.within_servo_limits &= analysis.peak_rpm[joint] <= analysis.servo_limit_rpm[joint];
  }
  return analysis;
}

std::set<std::string> fieldsAtFault(const GaitParams& gait, const GaitAnalysis& analysis) {
  // The fields are the reasons' keys: one mapping from checks to fields, not two.
  std::set<std::string> fields;
  for (const auto& [field, reason] : faultReasons(gait, analysis)) {
    fields.insert(field);
  }
  return fields;
}

std::map<std::string, std::string> faultReasons(const GaitParams& gait,
                                                const GaitAnalysis& analysis) {
  const bool high_level = std::holds_alternative<HighLevelGait>(gait);
  const std::string step_field = high_level ? "step_length_mm" : "ground_front_y_mm";
  std::map<std::string, std::string> reasons;
  const auto add = [&reasons](const std::string& field, const std::string& text) {
    std::string& r = reasons[field];
    r += (r.empty() ? "" : "\n") + text;
  };
  if (!analysis.within_speed_cap) {
    const std::string text = "theoretical speed " +
                             formatFixed(analysis.theoretical_speed_m_per_min, 2) + " m/min > " +
                             formatFixed(analysis.speed_cap_m_per_min, 0) +
                             " m/min cap; lower step length or frequency";
    add(step_field, text);
    add("frequency_hz", text);
  }
  if (!analysis.within_servo_limits) {
    static const char* joints[] = {"coxa", "femur", "tibia"};
    for (std::size_t j = 0; j < 3; ++j) {
      if (analysis.peak_rpm[j] > analysis.servo_limit_rpm[j]) {
        add("frequency_hz", std::string(joints[j]) + " " + formatFixed(analysis.peak_rpm[j], 0) +
                                " rpm > " + formatFixed(analysis.servo_limit_rpm[j], 0) +
                                " rpm servo limit at " + formatFixed(analysis.voltage_v, 1) +
                                " V; lower step length or frequency");
      }
    }
  }
  if (!analysis.reachable) {
    add(high_level ? "step_height_mm" : "air2_mm",
        std::to_string(analysis.unreachable_samples) + " of " +
            std::to_string(analysis.samples) +
            " foot targets out of the legs' reach; lower the step or lengthen the legs");
  }
  return reasons;
}

}  // namespace dyret
