#include "app/workbench/new_run_dialog.h"

#include <QComboBox>
#include <QDateTime>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QThread>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "engine/core/error.h"
#include "engine/core/format.h"
#include "engine/core/resource_paths.h"
#include "engine/core/text_file.h"
#include "engine/evo/experiment_fields.h"
#include "engine/io/experiment_config.h"
#include "engine/io/experiment_overrides.h"
#include "engine/sim/surface.h"

namespace dyret {

NewRunDialog::NewRunDialog(const QString& runs_folder, QWidget* parent)
    : QDialog(parent),
      runs_folder_(runs_folder),
      base_(new QComboBox(this)),
      surface_(new QComboBox(this)),
      run_path_(new QLineEdit(this)),
      summary_(new QLabel(this)),
      error_(new QLabel(this)) {
  setWindowTitle(tr("New evolution run"));
  setMinimumWidth(560);  // room for the run file's path
  try {
    for (const auto& entry : QDir(QString::fromStdString((resourceDir() / "experiments").string()))
                                 .entryInfoList({"*.yaml"}, QDir::Files, QDir::Name)) {
      base_->addItem(entry.baseName(), entry.absoluteFilePath());
    }
  } catch (const Error&) {
  }
  auto* browse_base = new QPushButton(tr("File..."), this);
  auto* base_row = new QHBoxLayout;
  base_row->addWidget(base_, 1);
  base_row->addWidget(browse_base);

  for (const Surface& s : surfacePresets()) {
    surface_->addItem(QString::fromStdString(s.name));
  }
  auto* browse_run = new QPushButton(tr("Save as..."), this);
  auto* run_row = new QHBoxLayout;
  run_row->addWidget(run_path_, 1);
  run_row->addWidget(browse_run);
  error_->setStyleSheet("color: #c0392b;");
  error_->setWordWrap(true);

  auto* form = new QFormLayout;
  form->addRow(tr("Based on"), base_row);
  // The common fields, as the experiment's field table describes them (name, range, unit).
  for (const char* key : {"population", "generations", "seed", "threads", "protocol", "voltage"}) {
    const ConfigField<ExperimentConfig>& field = *findField(experimentFields(), key);
    editors_.push_back({&field, editorFor(field)});
    form->addRow(QString::fromStdString(field.label), editors_.back().widget);
    if (field.key == "protocol") {
      form->addRow(tr("Surface"), surface_);  // a preset or a file: not a table field
    }
  }
  form->addRow(tr("Run file"), run_row);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  buttons->button(QDialogButtonBox::Ok)->setText(tr("Start"));
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(summary_);
  layout->addWidget(error_);
  layout->addWidget(buttons);

  connect(buttons, &QDialogButtonBox::accepted, this, &NewRunDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(base_, qOverload<int>(&QComboBox::activated), this,
          [this](int index) { setBase(base_->itemData(index).toString()); });
  connect(browse_base, &QPushButton::clicked, this, [this] {
    const QString file = QFileDialog::getOpenFileName(this, tr("Experiment config"), QString(),
                                                      tr("Experiments (*.yaml)"));
    if (!file.isEmpty()) {
      setBase(file);
    }
  });
  connect(browse_run, &QPushButton::clicked, this, [this] {
    const QString file =
        QFileDialog::getSaveFileName(this, tr("Run file"), run_path_->text(), tr("Runs (*.db)"));
    if (!file.isEmpty()) {
      run_path_->setText(file);
    }
  });
  connect(populationBox(), qOverload<int>(&QSpinBox::valueChanged), this,
          &NewRunDialog::updateSummary);
  connect(generationsBox(), qOverload<int>(&QSpinBox::valueChanged), this,
          &NewRunDialog::updateSummary);
  if (base_->count() > 0) {
    setBase(base_->itemData(0).toString());
  }
}

QWidget* NewRunDialog::editorFor(const ConfigField<ExperimentConfig>& field) {
  using Kind = ConfigField<ExperimentConfig>::Kind;
  switch (field.kind) {
    case Kind::kInteger: {
      auto* box = new QSpinBox(this);
      const double most = field.key == "threads"
                              ? std::min(field.max, double(std::max(1, QThread::idealThreadCount())))
                              : field.max;
      box->setRange(int(field.min), int(std::min(most, 2147483647.0)));
      if (field.key == "threads") {
        box->setToolTip(tr("Results do not depend on the thread count"));
      }
      return box;
    }
    case Kind::kNumber: {
      auto* box = new QDoubleSpinBox(this);
      box->setRange(field.min, field.max);
      box->setDecimals(field.decimals);
      box->setSingleStep(std::pow(10.0, -field.decimals));
      if (!field.unit.empty()) {
        box->setSuffix(QString::fromStdString(" " + field.unit));
      }
      return box;
    }
    case Kind::kChoice: {
      auto* box = new QComboBox(this);
      for (const std::string& c : field.choices) {
        box->addItem(QString::fromStdString(c));
      }
      return box;
    }
    case Kind::kFlag:
      break;
  }
  auto* box = new QComboBox(this);
  box->addItems({"false", "true"});
  return box;
}

QSpinBox* NewRunDialog::spinBox(const std::string& key) const {
  for (const FieldEditor& e : editors_) {
    if (e.field->key == key) {
      return qobject_cast<QSpinBox*>(e.widget);
    }
  }
  return nullptr;
}

void NewRunDialog::show(const FieldEditor& editor, const ExperimentConfig& config) {
  const auto& field = *editor.field;
  if (auto* spin = qobject_cast<QSpinBox*>(editor.widget)) {
    const double value = field.key == "population" ? config.resolvedPopulation() : field.number(config);
    spin->setValue(int(std::clamp(value, double(spin->minimum()), double(spin->maximum()))));
  } else if (auto* number = qobject_cast<QDoubleSpinBox*>(editor.widget)) {
    number->setValue(field.number(config));
  } else if (auto* combo = qobject_cast<QComboBox*>(editor.widget)) {
    combo->setCurrentText(QString::fromStdString(
        field.choice ? field.choice(config) : (field.number(config) != 0.0 ? "true" : "false")));
  }
}

std::string NewRunDialog::yamlValue(const FieldEditor& editor) const {
  if (auto* spin = qobject_cast<QSpinBox*>(editor.widget)) {
    return std::to_string(spin->value());
  }
  if (auto* number = qobject_cast<QDoubleSpinBox*>(editor.widget)) {
    return formatFixed(number->value(), editor.field->decimals);
  }
  return qobject_cast<QComboBox*>(editor.widget)->currentText().toStdString();
}

QString NewRunDialog::configSource() const {
  return base_path_;
}

QString NewRunDialog::runPath() const {
  return run_path_->text();
}

bool NewRunDialog::setBase(const QString& path) {
  error_->clear();
  try {
    const auto text = readWholeFile(path.toStdString());
    if (!text) {
      throw ConfigError(path.toStdString() + ": no such file or not readable");
    }
    const ExperimentConfig c = parseExperimentConfig(*text, path.toStdString());
    if (c.isTestProblem()) {
      throw ConfigError(path.toStdString() + ": problem: " + c.problem +
                        " is a test problem; the form is for robot runs (use the CLI)");
    }
    base_path_ = path;
    base_text_ = QString::fromStdString(*text);
    base_population_ = c.resolvedPopulation();
    for (const FieldEditor& editor : editors_) {
      show(editor, c);
    }
    if (surface_->findText(QString::fromStdString(c.surface.name)) < 0) {
      surface_->addItem(QString::fromStdString(c.surface.name));
    }
    surface_->setCurrentText(QString::fromStdString(c.surface.name));
    base_surface_ = surface_->currentText();
    const int index = base_->findData(path);
    if (index < 0) {
      base_->addItem(QFileInfo(path).fileName(), path);
      base_->setCurrentIndex(base_->count() - 1);
    } else {
      base_->setCurrentIndex(index);
    }
    suggestRunPath();
    updateSummary();
    return true;
  } catch (const Error& e) {
    error_->setText(QString::fromStdString(e.what()));
    return false;
  }
}

void NewRunDialog::suggestRunPath() {
  run_path_->setText(runs_folder_ + "/" + QFileInfo(base_path_).baseName() + "-" +
                     QDateTime::currentDateTime().toString("yyyyMMdd-HHmmss") + ".db");
}

void NewRunDialog::updateSummary() {
  summary_->setText(
      tr("%1 evaluations").arg(qint64(populationBox()->value()) * generationsBox()->value()));
}

void NewRunDialog::accept() {
  error_->clear();
  std::vector<ConfigOverride> changes{
      {"evaluations", std::nullopt},  // generations decide the budget from here on
  };
  for (const FieldEditor& editor : editors_) {
    if (editor.field->key != "population") {  // below: only when changed
      changes.push_back({editor.field->key, yamlValue(editor)});
    }
  }
  // A surface may be a file in the base config; keep it unless another one was chosen.
  if (surface_->currentText() != base_surface_) {
    changes.push_back({"surface", surface_->currentText().toStdString()});
  }
  if (populationBox()->value() != base_population_) {
    changes.push_back({"population", std::to_string(populationBox()->value())});
    changes.push_back({"population_by_complexity", "false"});
  }
  try {
    if (run_path_->text().isEmpty()) {
      throw ConfigError("run file: choose where the run is saved");
    }
    if (QFileInfo::exists(run_path_->text())) {
      throw ConfigError(run_path_->text().toStdString() +
                        ": exists already (open it with File > Open run to continue it)");
    }
    config_text_ = QString::fromStdString(
        overrideExperimentKeys(base_text_.toStdString(), base_path_.toStdString(), changes));
    QDir().mkpath(QFileInfo(run_path_->text()).absolutePath());
    QDialog::accept();
  } catch (const Error& e) {
    error_->setText(QString::fromStdString(e.what()));
  }
}

}  // namespace dyret
