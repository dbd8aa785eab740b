#pragma once

#include <QDialog>
#include <QString>
#include <string>
#include <vector>

#include "engine/core/config_field.h"
#include "engine/evo/experiment.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QSpinBox;

namespace dyret {

/// New evolution run: a preset or a config file as the base, the common fields as a form
/// (population, generations, seed, threads, protocol, surface, voltage) and the run file.
/// The resulting config is checked by the engine's reader before the dialog accepts.
class NewRunDialog : public QDialog {
  Q_OBJECT

 public:
  /// @param runs_folder where new run files go by default
  explicit NewRunDialog(const QString& runs_folder, QWidget* parent = nullptr);

  /// The config text to run (the base with the form's values), valid after accept().
  QString configText() const { return config_text_; }
  /// Names the base config in messages and the run's manifest.
  QString configSource() const;
  QString runPath() const;

  /// Chooses the base config (a preset's or any file's path) and fills the form from it.
  bool setBase(const QString& path);
  /// For tests and scripts: the form's fields.
  QSpinBox* populationBox() const { return spinBox("population"); }
  QSpinBox* generationsBox() const { return spinBox("generations"); }
  QSpinBox* seedBox() const { return spinBox("seed"); }

  void accept() override;

 private:
  /// One editor per field the form shows, built from the experiment's field table.
  struct FieldEditor {
    const ConfigField<ExperimentConfig>* field;
    QWidget* widget;
  };
  QWidget* editorFor(const ConfigField<ExperimentConfig>& field);
  QSpinBox* spinBox(const std::string& key) const;
  void show(const FieldEditor& editor, const ExperimentConfig& config);
  /// The editor's value as a YAML scalar.
  std::string yamlValue(const FieldEditor& editor) const;
  void updateSummary();
  void suggestRunPath();

  QString runs_folder_;
  QString base_path_;
  QString base_text_;
  QComboBox* base_;
  std::vector<FieldEditor> editors_;
  QComboBox* surface_;
  QLineEdit* run_path_;
  QLabel* summary_;
  QLabel* error_;
  int base_population_{0};
  QString base_surface_;
  QString config_text_;
};

}  // namespace dyret
