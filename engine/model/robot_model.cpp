#include "engine/model/robot_model.h"

#include <numeric>
#include <utility>

namespace dyret {

RobotModel::RobotModel(std::string name, std::vector<Link> links, std::vector<Joint> joints,
                       int root_link, std::array<LegDescription, 4> legs)
    : name_(std::move(name)),
      links_(std::move(links)),
      joints_(std::move(joints)),
      root_link_(root_link),
      legs_(std::move(legs)) {}

double RobotModel::totalMassKg() const {
  return std::accumulate(links_.begin(), links_.end(), 0.0,
                         [](double sum, const Link& link) { return sum + link.mass_kg; });
}

std::optional<int> RobotModel::findLink(const std::string& name) const {
  for (std::size_t i = 0; i < links_.size(); ++i) {
    if (links_[i].name == name) {
      return static_cast<int>(i);
    }
  }
  return std::nullopt;
}

std::optional<int> RobotModel::findJoint(const std::string& name) const {
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    if (joints_[i].name == name) {
      return static_cast<int>(i);
    }
  }
  return std::nullopt;
}

}  // namespace dyret
