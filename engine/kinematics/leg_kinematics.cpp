#include "engine/kinematics/leg_kinematics.h"

#include <algorithm>
#include <cmath>

#include "engine/core/angles.h"

namespace dyret {

LegGeometry LegGeometry::dyret(const LegExtension& extension) {
  return fromModel(LegLengths{72.0, 185.0, 255.0}, extension);
}

LegGeometry LegGeometry::fromModel(const LegLengths& base, const LegExtension& extension) {
  return LegGeometry{base.coxa_offset_mm, base.femur_mm + std::max(0.0, extension.femur_mm),
                     base.tibia_mm + std::max(0.0, extension.tibia_mm)};
}

std::string_view ikStatusName(IkStatus status) {
  switch (status) {
    case IkStatus::kSolved:
      return "solved";
    case IkStatus::kOutOfReach:
      return "out of reach";
    case IkStatus::kBeyondJointLimits:
      return "beyond joint limits";
  }
  return "unknown";
}

IkResult solveLegIk(Leg leg, const Eigen::Vector3d& target_mm, const LegGeometry& geometry,
                    const LegJointLimits& limits) {
  IkResult result;
  if (!target_mm.allFinite()) {
    return result;
  }
  const double x = target_mm.x();
  const double y = target_mm.y();
  const double z = target_mm.z();

  // Coxa: the leg plane contains the coxa (y) axis and the foot; the leg points away from the
  // axis at distance s in the x-z plane.
  const double s = std::hypot(x, z);
  if (s < 1e-9) {
    return result;
  }
  const double coxa = std::atan2(-x, -z);

  // Femur and tibia: a planar two-link chain from the femur axis, u along the leg, w forward-
  // negative (w = -y, so positive angles move the foot backwards).
  const double u = s - geometry.coxa_offset_mm;
  const double w = -y;
  const double lf = geometry.femur_mm;
  const double lt = geometry.tibia_mm;
  const double d = std::hypot(u, w);
  constexpr double kTolerance = 1e-9;
  if (d > lf + lt + kTolerance || d < std::abs(lf - lt) - kTolerance) {
    return result;
  }
  const double cos_knee = std::clamp((d * d - lf * lf - lt * lt) / (2.0 * lf * lt), -1.0, 1.0);
  // Front knees sit behind the hip (negative tibia angle), rear knees in front of it.
  const double tibia = isFrontLeg(leg) ? -std::acos(cos_knee) : std::acos(cos_knee);
  const double femur =
      std::atan2(w, u) - std::atan2(lt * std::sin(tibia), lf + lt * std::cos(tibia));

  result.angles = LegAngles{wrapAngle(coxa), wrapAngle(femur), wrapAngle(tibia)};
  const auto within = [&limits](double angle) {
    return angle >= limits.lower_rad && angle <= limits.upper_rad;
  };
  result.status = within(result.angles.coxa_rad) && within(result.angles.femur_rad) &&
                          within(result.angles.tibia_rad)
                      ? IkStatus::kSolved
                      : IkStatus::kBeyondJointLimits;
  return result;
}

Eigen::Vector3d legForwardKinematics(const LegAngles& angles, const LegGeometry& geometry) {
  const double knee = angles.femur_rad + angles.tibia_rad;
  const double s = geometry.coxa_offset_mm + geometry.femur_mm * std::cos(angles.femur_rad) +
                   geometry.tibia_mm * std::cos(knee);
  return Eigen::Vector3d(
      -s * std::sin(angles.coxa_rad),
      -(geometry.femur_mm * std::sin(angles.femur_rad) + geometry.tibia_mm * std::sin(knee)),
      -s * std::cos(angles.coxa_rad));
}

}  // namespace dyret
