#pragma once

#include <functional>
#include <string>
#include <vector>

#include "engine/eval/calibration.h"
#include "engine/eval/measured_walks.h"
#include "engine/model/robot_model.h"

namespace dyret {

/// The parameters `calibrate` can fit. Friction and contact stiffness are fitted per surface
/// of the measurements (one parameter each); backlash and gear friction are one for all servos.
enum class CalibrationParameter { kFriction, kContactStiffness, kServoBacklash, kServoFriction };

/// The names `--fit` takes, for messages: "friction, contact_stiffness, ...".
inline constexpr const char* kCalibrationParameterNames =
    "friction, contact_stiffness, servo_backlash, servo_friction";
/// "friction", "contact_stiffness", "servo_backlash", "servo_friction"; nullopt otherwise.
std::optional<CalibrationParameter> parseCalibrationParameter(const std::string& name);

struct CalibrationFitOptions {
  std::vector<CalibrationParameter> fit;
  int seeds{3};              ///< noise seeds per cell at every step (the same seeds each time)
  int max_evaluations{40};   ///< objective evaluations (each walks every cell `seeds` times)
  int threads{1};
  /// Where the fit starts (`calibrate --from`): its values replace the surfaces' and the
  /// simulation's own, and those it has but the fit does not name are kept in the result.
  std::optional<Calibration> start;
};

struct CalibrationFit {
  Calibration calibration;
  double loss{0.0};          ///< of the calibration returned
  double start_loss{0.0};    ///< of the parameters it started from
  int objective_evaluations{0};
};

/// The loss of a set of walks against the measured: the mean over cells of the squared relative
/// error of the mean speed, plus the share of seeds that fell in cells the robot walked.
double calibrationLoss(const RobotModel& model, const MeasuredWalks& walks,
                       const EvaluationEnvironment& environment, const Calibration& calibration,
                       int seeds, int threads);

/// Fits the named parameters with Nelder-Mead (NLopt) inside their bounds (friction 0.05-1.5,
/// contact stiffness 10^3-10^6 N/m on a log scale, backlash 0-0.05 rad, gear friction 0-1 N m),
/// starting from the surfaces' own values and the simulation's backlash and gear friction (or
/// from `options.start`). Noise-aware: every loss walks each cell with the same
/// `seeds` noise seeds (common random numbers), so the loss is a deterministic function of the
/// parameters and the fit is the same at any thread count.
CalibrationFit fitCalibration(const RobotModel& model, const MeasuredWalks& walks,
                              const EvaluationEnvironment& environment,
                              const CalibrationFitOptions& options,
                              const std::function<void(const std::string&)>& progress = {});

}  // namespace dyret
