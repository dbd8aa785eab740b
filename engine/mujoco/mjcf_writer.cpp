#include "engine/mujoco/mjcf_writer.h"

#include <algorithm>
#include <functional>
#include <locale>
#include <sstream>

namespace dyret {

namespace {

// Robot geoms collide with the ground only, never with each other.
constexpr int kRobotType = 2;
constexpr int kRobotAffinity = 1;
constexpr int kGroundType = 1;
constexpr int kGroundAffinity = 2;

/// Numbers written so the compiled model holds exactly the doubles Bullet's world is built from.
class Mjcf {
 public:
  Mjcf() {
    out_.imbue(std::locale::classic());
    out_.precision(17);
  }
  Mjcf& operator<<(const std::string& text) {
    out_ << text;
    return *this;
  }
  Mjcf& operator<<(double value) {
    out_ << value;
    return *this;
  }
  Mjcf& operator<<(int value) {
    out_ << value;
    return *this;
  }
  Mjcf& operator<<(char c) {
    out_ << c;
    return *this;
  }
  Mjcf& vec(const Eigen::Vector3d& v) {
    out_ << v.x() << ' ' << v.y() << ' ' << v.z();
    return *this;
  }
  Mjcf& quat(const Eigen::Matrix3d& rotation) {
    const Eigen::Quaterniond q(rotation);
    out_ << q.w() << ' ' << q.x() << ' ' << q.y() << ' ' << q.z();
    return *this;
  }
  std::string str() const { return out_.str(); }

 private:
  std::ostringstream out_;
};

void writeContact(Mjcf& x, const MujocoContact& c) {
  x << " friction=\"" << c.friction << " 0 0\" solref=\"" << -c.stiffness_per_kg << ' '
    << -c.damping_per_kg << "\" solimp=\"" << c.impedance << ' ' << c.impedance
    << " 0.001 0.5 2\" priority=\"1\" condim=\"3\" contype=\"" << kGroundType << "\" conaffinity=\""
    << kGroundAffinity << "\"";
}

void writeGround(Mjcf& x, const WorldGround& ground, double foot_mass_kg, double time_step_s) {
  if (const CourseGround* course = ground.course()) {
    for (std::size_t p = 0; p < course->patches.size(); ++p) {
      const GroundPatch& patch = course->patches[p];
      const Eigen::Vector3d centre(0.5 * (patch.x_min_m + patch.x_max_m),
                                   0.5 * (patch.y_min_m + patch.y_max_m), 0.0);
      const auto [lo, hi] = patchHeightRange(*course, patch);
      x << "    <geom name=\"" << mujocoGroundGeomName(int(p)) << "\"";
      if (lo == 0.0F && hi == 0.0F) {
        // Flat: a slab, as Bullet's.
        x << " type=\"box\" size=\"" << 0.5 * (patch.x_max_m - patch.x_min_m) << ' '
          << 0.5 * (patch.y_max_m - patch.y_min_m) << " 0.5\" pos=\"" << centre.x() << ' '
          << centre.y() << " -0.5\"";
      } else {
        x << " type=\"hfield\" hfield=\"" << mujocoHeightfieldName(int(p)) << "\" pos=\""
          << centre.x() << ' ' << centre.y() << ' ' << double(lo) << "\"";
      }
      writeContact(x, mujocoContact(patch.surface, foot_mass_kg, time_step_s));
      x << "/>\n";
    }
    return;
  }
  x << "    <geom name=\"" << mujocoGroundGeomName(0) << "\"";
  if (const Heightfield* field = ground.roughField()) {
    x << " type=\"hfield\" hfield=\"" << mujocoHeightfieldName(0) << "\" pos=\"0 0 "
      << double(field->min_height_m) << "\"";
  } else {
    x << " type=\"plane\" size=\"50 50 0.1\"";
  }
  writeContact(x, mujocoContact(ground.surface(), foot_mass_kg, time_step_s));
  x << "/>\n";
}

/// A heightfield asset: its grid's half extents, its height range and a base below it.
void writeHeightfieldAsset(Mjcf& x, int index, int columns, int rows, double spacing_m, float lo,
                           float hi) {
  const double range = std::max(double(hi) - double(lo), 1e-6);
  x << "    <hfield name=\"" << mujocoHeightfieldName(index) << "\" nrow=\"" << rows << "\" ncol=\""
    << columns << "\" size=\"" << 0.5 * (columns - 1) * spacing_m << ' '
    << 0.5 * (rows - 1) * spacing_m << ' ' << range << " 0.1\"/>\n";
}

void writeHeightfieldAssets(Mjcf& x, const WorldGround& ground) {
  if (const CourseGround* course = ground.course()) {
    for (std::size_t p = 0; p < course->patches.size(); ++p) {
      const GroundPatch& patch = course->patches[p];
      const auto [lo, hi] = patchHeightRange(*course, patch);
      if (lo != 0.0F || hi != 0.0F) {
        writeHeightfieldAsset(x, int(p), patch.last_column - patch.first_column + 1,
                              patch.last_row - patch.first_row + 1, course->spacing_m, lo, hi);
      }
    }
  } else if (const Heightfield* field = ground.roughField()) {
    writeHeightfieldAsset(x, 0, field->samples_per_side, field->samples_per_side, field->spacing_m,
                          field->min_height_m, field->max_height_m);
  }
}

void writeShape(Mjcf& x, const Shape& shape, const Eigen::Isometry3d& pose) {
  x << "<geom";
  switch (shape.type) {
    case Shape::Type::kBox:
      x << " type=\"box\" size=\"";
      x.vec(Eigen::Vector3d(shape.size / 2.0));
      break;
    case Shape::Type::kCylinder:
      x << " type=\"cylinder\" size=\"" << shape.size.x() << ' ' << shape.size.y() / 2.0;
      break;
    case Shape::Type::kSphere:
      x << " type=\"sphere\" size=\"" << shape.size.x();
      break;
  }
  x << "\" pos=\"";
  x.vec(pose.translation());
  x << "\" quat=\"";
  x.quat(pose.linear());
  // The ground's friction and softness decide (its priority); the bodies carry the mass.
  x << "\" friction=\"0 0 0\" contype=\"" << kRobotType << "\" conaffinity=\"" << kRobotAffinity
    << "\"/>";
}

}  // namespace

std::pair<float, float> patchHeightRange(const CourseGround& course, const GroundPatch& patch) {
  float lo = course.heightSample(patch.first_column, patch.first_row);
  float hi = lo;
  for (int j = patch.first_row; j <= patch.last_row; ++j) {
    for (int i = patch.first_column; i <= patch.last_column; ++i) {
      lo = std::min(lo, course.heightSample(i, j));
      hi = std::max(hi, course.heightSample(i, j));
    }
  }
  return {lo, hi};
}

MujocoContact mujocoContact(const Surface& surface, double foot_mass_kg, double time_step_s) {
  MujocoContact c;
  c.friction = surface.friction;
  // MuJoCo's soft contact: a = -(d / (1 - d)) (b v + k r) / m beyond the free motion, so a
  // spring of K (N/m) on a mass m is k = K (1 - d) / (d m).
  const double scale = (1.0 - c.impedance) / (c.impedance * foot_mass_kg);
  const double stiffness = surface.contact_stiffness_n_per_m;
  // An implicit step of the spring removes dt K / (B + dt K) of the penetration. At 0.8 (10^6
  // N/m, 10^3 N s/m at 4 ms) the soft contact chatters; the bundled stiff surfaces, at 0.44, do
  // not. So a stiffer spring gets the damping that holds it at a half; that damping shrinks with
  // the step, and at a fine enough step the surface is as asked.
  const double damping = std::max(surface.contact_damping_n_s_per_m, time_step_s * stiffness);
  c.stiffness_per_kg = stiffness * scale;
  c.damping_per_kg = damping * scale;
  return c;
}

std::string mujocoBodyName(int body) {
  return "body" + std::to_string(body);
}
std::string mujocoJointName(int body) {
  return "joint" + std::to_string(body);
}
std::string mujocoGroundGeomName(int patch) {
  return "ground" + std::to_string(patch);
}
std::string mujocoHeightfieldName(int patch) {
  return "hfield" + std::to_string(patch);
}
std::string mujocoExtensionName(int body) {
  return "extension" + std::to_string(body);
}

std::string writeMjcf(const RobotModel& model, const std::vector<RigidBody>& bodies,
                      const WorldGround& ground, const SimConfig& config) {
  double robot_mass = 0.0;
  for (const RigidBody& body : bodies)
    robot_mass += body.mass_kg;
  const auto is_foot_link = [&](int link) {
    return std::any_of(model.legs().begin(), model.legs().end(),
                       [link](const LegDescription& leg) { return leg.foot_link == link; });
  };

  Mjcf x;
  x << "<mujoco model=\"dyret\">\n"
    << "  <compiler angle=\"radian\" inertiafromgeom=\"false\" boundmass=\"1e-6\" "
       "boundinertia=\"1e-9\"/>\n"
    // Euler: joint damping is integrated implicitly, which is what keeps the servos' stiff
    // back-EMF damping stable at 250 Hz.
    << "  <option timestep=\"" << config.time_step_s << "\" gravity=\"0 0 -9.81\" "
    << "integrator=\"Euler\" cone=\"pyramidal\" solver=\"Newton\" iterations=\""
    << std::max(config.solver_iterations, 1) << "\" tolerance=\"1e-10\"/>\n"
    // Room for a robot lying on rough ground (a full buffer is an error, never a dropped
    // contact); MuJoCo sizes each world's stack from njmax squared, and at 600 rows its 15 MB
    // per evaluation halved the speed-up of a second thread.
    << "  <size njmax=\"300\" nconmax=\"100\"/>\n"
    << "  <asset>\n";
  writeHeightfieldAssets(x, ground);
  x << "  </asset>\n  <worldbody>\n";
  writeGround(x, ground, robot_mass / 4.0, config.time_step_s);

  // Bodies nested as their parents are; each one's frame is its joint's (the base's: the body
  // plate's), where the members' poses are given.
  const std::function<void(int, int)> write_body = [&](int b, int depth) {
    const RigidBody& body = bodies[std::size_t(b)];
    const std::string indent(std::size_t(2 * depth + 4), ' ');
    x << indent << "<body name=\"" << mujocoBodyName(b) << "\"";
    if (b > 0) {
      x << " pos=\"";
      x.vec(body.joint_frame_in_parent.translation());
      x << "\" quat=\"";
      x.quat(body.joint_frame_in_parent.linear());
      x << "\"";
    }
    x << ">\n" << indent << "  ";
    if (b == 0) {
      x << "<freejoint name=\"" << mujocoJointName(0) << "\"/>";
    } else {
      const Joint& joint = model.joints()[std::size_t(body.joint)];
      x << "<joint name=\"" << mujocoJointName(b) << "\" type=\""
        << (body.prismatic ? "slide" : "hinge") << "\" axis=\"";
      x.vec(joint.axis);
      x << "\" limited=\"false\" damping=\"0\"/>";
    }
    x << "\n" << indent << "  <inertial pos=\"";
    x.vec(body.com_m);
    x << "\" mass=\"" << body.mass_kg << "\" diaginertia=\"";
    x.vec(body.principal_inertia);
    x << "\"/>\n";
    for (const auto& [link, pose] : body.members) {
      if (!(config.all_links_collide || b == 0 || is_foot_link(link)))
        continue;
      for (const Shape& shape : model.links()[std::size_t(link)].collisions) {
        x << indent << "  ";
        writeShape(x, shape, pose * shape.origin);
        x << "\n";
      }
    }
    for (std::size_t c = 0; c < bodies.size(); ++c) {
      if (bodies[c].parent_body == b)
        write_body(int(c), depth + 1);
    }
    x << indent << "</body>\n";
  };
  write_body(0, 0);
  x << "  </worldbody>\n  <actuator>\n";
  // Servos: a torque the world sets each step from the DC motor (MujocoWorld).
  for (std::size_t b = 1; b < bodies.size(); ++b) {
    if (!bodies[b].prismatic) {
      x << "    <motor joint=\"" << mujocoJointName(int(b)) << "\" ctrllimited=\"false\"/>\n";
    }
  }
  x << "  </actuator>\n  <equality>\n";
  // Moving extensions: held at their setpoint by a constraint the world moves each step (the
  // lead screws are not back-drivable; a stiff explicit spring would not be stable at 4 ms).
  for (std::size_t b = 1; b < bodies.size(); ++b) {
    if (bodies[b].prismatic) {
      x << "    <joint name=\"" << mujocoExtensionName(int(b)) << "\" joint1=\""
        << mujocoJointName(int(b)) << "\" polycoef=\"0 0 0 0 0\" solref=\""
        << 2.0 * config.time_step_s << " 1\" solimp=\"0.99 0.99 0.001 0.5 2\"/>\n";
    }
  }
  x << "  </equality>\n</mujoco>\n";
  return x.str();
}

}  // namespace dyret
