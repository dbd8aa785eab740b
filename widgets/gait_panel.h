#pragma once

#include <QString>
#include <QWidget>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "engine/gait/gait_params.h"

class QComboBox;
class QDoubleSpinBox;
class QSlider;
class QFormLayout;
class QLabel;

namespace dyret {

/// Labelled slider + spin box with units for every parameter of the chosen controller, built
/// from the engine's field table; the controller choice and the complexity slider on top.
class GaitPanel : public QWidget {
  Q_OBJECT

 public:
  explicit GaitPanel(QWidget* parent = nullptr);

  /// Shows a gait without emitting gaitChanged.
  void setGait(const GaitParams& gait);
  /// The robot's controller lifts each foot for this share whatever the gait says (dyret-2018):
  /// the lift duration's label and tooltip say so. Unset: the gait's own is walked.
  void setFixedLiftDuration(std::optional<double> lift);
  const GaitParams& gait() const { return gait_; }
  double complexity() const;
  /// The complexity row (shown for the variable-complexity controller only).
  QWidget* complexityRow() const { return complexity_row_; }
  /// Field paths (e.g. "frequency_hz") to show in red; `reasons` (by path) go in their tooltips.
  void markProblems(const std::set<std::string>& paths,
                    const std::map<std::string, std::string>& reasons = {});
  /// The field path of the last edit ("step_height_mm"; "controller" for a controller switch).
  const QString& lastEditedField() const { return last_edited_; }
  /// The note under the fields (a typed value clamped), empty when none.
  QString noteText() const;
  /// The slider of a field path, for tests and scripts.
  QSlider* slider(const std::string& path) const;
  QDoubleSpinBox* spinBox(const std::string& path) const;

 signals:
  void gaitChanged(const dyret::GaitParams& gait);
  void complexityChanged(double complexity);
  /// Something the user should know about an edit (a typed value was out of range).
  void note(const QString& text);

 private:
  void rebuild();
  void fieldEdited(std::size_t index, double value);
  void showNote(const QString& text);

  GaitParams gait_{HighLevelGait{}};
  QComboBox* controller_;
  QSlider* complexity_;
  QWidget* complexity_row_{nullptr};
  QLabel* complexity_label_{nullptr};
  QLabel* complexity_value_{nullptr};
  QWidget* fields_widget_;
  QFormLayout* fields_layout_;
  std::vector<QSlider*> sliders_;
  std::vector<QDoubleSpinBox*> spins_;
  std::vector<QString> help_;  ///< each field's tooltip: meaning, unit, range
  QLabel* note_{nullptr};
  QString last_edited_;
  bool updating_{false};
  std::optional<double> fixed_lift_duration_;
};

}  // namespace dyret
