#include "engine/eval/calibration_fit.h"

#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <set>

#include "engine/core/error.h"
#include "engine/core/format.h"

namespace dyret {

namespace {

/// The most gear friction a fit tries (N m): a seventh of the MX-64's stall torque at 14.8 V.
constexpr double kMaxServoFrictionNm = 1.0;

/// One fitted number: which parameter, on which surface, and its map from [0, 1].
struct Variable {
  CalibrationParameter parameter;
  std::string surface;  ///< empty for the servos' backlash and friction

  double value(double x) const {
    switch (parameter) {
      case CalibrationParameter::kFriction:
        return 0.05 + 1.45 * x;
      case CalibrationParameter::kContactStiffness:
        return std::pow(10.0, 3.0 + 3.0 * x);
      case CalibrationParameter::kServoBacklash:
        return 0.05 * x;
      case CalibrationParameter::kServoFriction:
        return kMaxServoFrictionNm * x;
    }
    return 0.0;
  }
  double position(double value) const {
    switch (parameter) {
      case CalibrationParameter::kFriction:
        return std::clamp((value - 0.05) / 1.45, 0.0, 1.0);
      case CalibrationParameter::kContactStiffness:
        return std::clamp((std::log10(value) - 3.0) / 3.0, 0.0, 1.0);
      case CalibrationParameter::kServoBacklash:
        return std::clamp(value / 0.05, 0.0, 1.0);
      case CalibrationParameter::kServoFriction:
        return std::clamp(value / kMaxServoFrictionNm, 0.0, 1.0);
    }
    return 0.0;
  }
  std::string name() const {
    switch (parameter) {
      case CalibrationParameter::kFriction:
        return "friction." + surface;
      case CalibrationParameter::kContactStiffness:
        return "contact_stiffness." + surface;
      case CalibrationParameter::kServoBacklash:
        return "servo_backlash_rad";
      case CalibrationParameter::kServoFriction:
        return "servo_friction_nm";
    }
    return "";
  }
};

Calibration calibrationAt(const std::vector<Variable>& variables, const std::vector<double>& x,
                          Calibration base) {
  for (std::size_t i = 0; i < variables.size(); ++i) {
    const Variable& v = variables[i];
    const double value = v.value(x[i]);
    switch (v.parameter) {
      case CalibrationParameter::kFriction:
        base.surfaces[v.surface].friction = value;
        break;
      case CalibrationParameter::kContactStiffness:
        base.surfaces[v.surface].contact_stiffness_n_per_m = value;
        break;
      case CalibrationParameter::kServoBacklash:
        base.servo_backlash_rad = value;
        break;
      case CalibrationParameter::kServoFriction:
        base.servo_friction_nm = value;
        break;
    }
  }
  return base;
}

struct Objective {
  const RobotModel* model;
  const MeasuredWalks* walks;
  const EvaluationEnvironment* environment;
  const CalibrationFitOptions* options;
  const std::function<void(const std::string&)>* progress;
  std::vector<Variable> variables;
  Calibration base;
  int evaluations{0};
  double best_loss{1e300};
  Calibration best;
  nlopt_opt opt{nullptr};
  std::exception_ptr failure;
};

double objective(unsigned n, const double* x, Objective& o) {
  const Calibration c = calibrationAt(o.variables, std::vector<double>(x, x + n), o.base);
  const double loss = calibrationLoss(*o.model, *o.walks, *o.environment, c, o.options->seeds,
                                      o.options->threads);
  ++o.evaluations;
  if (loss < o.best_loss) {
    o.best_loss = loss;
    o.best = c;
  }
  if (*o.progress) {
    std::string line = "step " + std::to_string(o.evaluations) + ": loss " + formatFixed(loss, 4);
    for (unsigned i = 0; i < n; ++i) {
      line += ", " + o.variables[i].name() + " " + formatNumber(o.variables[i].value(x[i]));
    }
    (*o.progress)(line);
  }
  return loss;
}

/// NLopt is C: an exception must not cross it. The callback keeps it and stops the run.
double guardedObjective(unsigned n, const double* x, double* /*gradient*/, void* data) {
  auto& o = *static_cast<Objective*>(data);
  try {
    return objective(n, x, o);
  } catch (...) {
    o.failure = std::current_exception();
    nlopt_force_stop(o.opt);
    return HUGE_VAL;
  }
}

}  // namespace

std::optional<CalibrationParameter> parseCalibrationParameter(const std::string& name) {
  if (name == "friction") return CalibrationParameter::kFriction;
  if (name == "contact_stiffness") return CalibrationParameter::kContactStiffness;
  if (name == "servo_backlash") return CalibrationParameter::kServoBacklash;
  if (name == "servo_friction")
    return CalibrationParameter::kServoFriction;
  return std::nullopt;
}

double calibrationLoss(const RobotModel& model, const MeasuredWalks& walks,
                       const EvaluationEnvironment& environment, const Calibration& calibration,
                       int seeds, int threads) {
  double loss = 0.0;
  for (const MeasuredCell& cell : walks.cells) {
    double sum = 0.0;
    int falls = 0;
    for (const EvaluationResult& r :
         walkMeasuredCell(model, walks, cell, environment, seeds, threads, &calibration)) {
      sum += r.speed_m_per_min;
      falls += r.status == EvaluationStatus::kFell ? 1 : 0;
    }
    const double rel = (sum / seeds - cell.mean_m_per_min) / cell.mean_m_per_min;
    loss += rel * rel + (cell.mean_m_per_min > 0.0 ? double(falls) / seeds : 0.0);
  }
  return loss / static_cast<double>(walks.cells.size());
}

CalibrationFit fitCalibration(const RobotModel& model, const MeasuredWalks& walks,
                              const EvaluationEnvironment& environment,
                              const CalibrationFitOptions& options,
                              const std::function<void(const std::string&)>& progress) {
  Objective o{&model, &walks, &environment, &options, &progress, {}, {}, 0, 1e300, {}, nullptr,
              nullptr};
  // A start calibration's values are where the fit begins, and those it does not fit stay.
  o.base = options.start.value_or(Calibration{});
  o.base.robot = walks.robot.name;
  // The servo model the fit walks is part of what it fits: a fit with the rotors says so.
  if (environment.sim.servo_rotor_inertia) {
    o.base.servo_rotor_inertia = true;
  }
  SimConfig start_sim = environment.sim;
  applyCalibration(o.base, start_sim);
  // The variables, in a fixed order: each parameter, then each surface in first-use order.
  std::vector<std::string> surfaces;
  std::set<std::string> seen;
  std::map<std::string, Surface> surface_of;
  for (const MeasuredCell& cell : walks.cells) {
    if (seen.insert(cell.surface.name).second) {
      surfaces.push_back(cell.surface.name);
      surface_of[cell.surface.name] = cell.surface;
      applyCalibration(o.base, surface_of[cell.surface.name]);
    }
  }
  std::vector<double> x;
  for (CalibrationParameter p : options.fit) {
    if (p == CalibrationParameter::kServoBacklash || p == CalibrationParameter::kServoFriction) {
      o.variables.push_back({p, ""});
      x.push_back(o.variables.back().position(p == CalibrationParameter::kServoBacklash
                                                  ? start_sim.servo_backlash_rad
                                                  : start_sim.servo_friction_nm));
      continue;
    }
    for (const std::string& s : surfaces) {
      o.variables.push_back({p, s});
      const Surface& surface = surface_of[s];
      x.push_back(o.variables.back().position(p == CalibrationParameter::kFriction
                                                  ? surface.friction
                                                  : surface.contact_stiffness_n_per_m));
    }
  }
  if (o.variables.empty()) {
    throw ConfigError(std::string("--fit: name at least one of ") + kCalibrationParameterNames);
  }
  CalibrationFit fit;
  fit.start_loss = calibrationLoss(model, walks, environment, calibrationAt(o.variables, x, o.base),
                                   options.seeds, options.threads);
  const unsigned n = static_cast<unsigned>(o.variables.size());
  nlopt_opt opt = nlopt_create(NLOPT_LN_NELDERMEAD, n);
  o.opt = opt;
  nlopt_set_lower_bounds1(opt, 0.0);
  nlopt_set_upper_bounds1(opt, 1.0);
  nlopt_set_initial_step1(opt, 0.15);
  nlopt_set_maxeval(opt, options.max_evaluations);
  nlopt_set_min_objective(opt, guardedObjective, &o);
  double loss = 0.0;
  nlopt_optimize(opt, x.data(), &loss);
  nlopt_destroy(opt);
  if (o.failure) {
    std::rethrow_exception(o.failure);
  }
  fit.calibration = o.evaluations > 0 && o.best_loss < fit.start_loss
                        ? o.best
                        : calibrationAt(o.variables, x, o.base);
  fit.loss = std::min(o.best_loss, fit.start_loss);
  fit.objective_evaluations = o.evaluations;
  return fit;
}

}  // namespace dyret
