#include "engine/eval/foot_trace.h"

#include <cmath>
#include <cstdio>

#include "engine/sim/imu_model.h"
#include "engine/sim/physics_world.h"

namespace dyret {

FootTraceRow footTraceRow(const PhysicsWorld& world, bool walking) {
  const PhysicsState& state = world.state();
  FootTraceRow row;
  row.time_s = state.time_s;
  row.walking = walking;
  row.body_m = state.base_pose.translation();
  row.yaw_rad = attitudeOf(state.base_pose.linear()).yaw_rad;
  row.body_velocity_m_per_s = state.base_velocity_m_per_s;
  row.feet_m = world.footPositions();
  for (std::size_t leg = 0; leg < 4; ++leg) {
    row.contact[leg] = state.feet[leg].in_contact;
    row.normal_force_n[leg] = state.feet[leg].force_n.z();
  }
  return row;
}

std::string footTraceCsv(const std::vector<FootTraceRow>& rows) {
  std::string csv =
      "time_s,walking,body_x_m,body_y_m,body_z_m,yaw_rad,body_vx_m_per_s,body_vy_m_per_s";
  for (const char* leg : {"fl", "fr", "br", "bl"}) {
    for (const char* column : {"_x_m", "_y_m", "_z_m", "_contact", "_fz_n"}) {
      csv += std::string(",") + leg + column;
    }
  }
  csv += '\n';
  char cell[64];
  const auto add = [&](const char* format, double value) {
    std::snprintf(cell, sizeof cell, format, value);
    csv += cell;
  };
  for (const FootTraceRow& r : rows) {
    add("%.4f", r.time_s);
    csv += r.walking ? ",1" : ",0";
    for (int i = 0; i < 3; ++i) {
      add(",%.5f", r.body_m[i]);
    }
    add(",%.5f", r.yaw_rad);
    add(",%.5f", r.body_velocity_m_per_s.x());
    add(",%.5f", r.body_velocity_m_per_s.y());
    for (std::size_t leg = 0; leg < 4; ++leg) {
      for (int i = 0; i < 3; ++i) {
        add(",%.5f", r.feet_m[leg][i]);
      }
      csv += r.contact[leg] ? ",1" : ",0";
      add(",%.2f", r.normal_force_n[leg]);
    }
    csv += '\n';
  }
  return csv;
}

StanceSlip stanceSlip(const std::vector<FootTraceRow>& rows, double min_body_speed_m_per_s) {
  // The way the body walks at a row: along its heading (its y axis), forwards or backwards as
  // it went over the second either side, so neither the wag's sway nor a step's surge counts.
  constexpr double kWindowS = 1.0;
  StanceSlip slip;
  std::size_t lo = 0;
  std::size_t hi = 0;
  for (std::size_t i = 0; i + 1 < rows.size(); ++i) {
    const FootTraceRow& a = rows[i];
    const FootTraceRow& b = rows[i + 1];
    if (!a.walking || !b.walking) {
      continue;
    }
    while (rows[lo].time_s < a.time_s - kWindowS) {
      ++lo;
    }
    while (hi + 1 < rows.size() && rows[hi + 1].time_s <= a.time_s + kWindowS) {
      ++hi;
    }
    const double window_s = rows[hi].time_s - rows[lo].time_s;
    const Eigen::Vector2d heading(-std::sin(a.yaw_rad), std::cos(a.yaw_rad));
    const double went = heading.dot((rows[hi].body_m - rows[lo].body_m).head<2>());
    if (window_s <= 0.0 || std::abs(went) < min_body_speed_m_per_s * window_s) {
      continue;
    }
    const Eigen::Vector2d way = went > 0.0 ? heading : Eigen::Vector2d(-heading);
    const double dt = b.time_s - a.time_s;
    slip.moving_s += dt;
    slip.body_travel_m += way.dot((b.body_m - a.body_m).head<2>());
    for (std::size_t leg = 0; leg < 4; ++leg) {
      if (a.contact[leg] && b.contact[leg]) {
        slip.slid_m[leg] += way.dot((b.feet_m[leg] - a.feet_m[leg]).head<2>());
        slip.stance_s[leg] += dt;
      }
    }
  }
  return slip;
}

}  // namespace dyret
