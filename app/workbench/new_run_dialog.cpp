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

#include "engine/core/error.h"
#include "engine/core/resource_paths.h"
#include "engine/core/text_file.h"
#include "engine/io/experiment_config.h"
#include "engine/io/experiment_overrides.h"
#include "engine/model/supply_voltage.h"
#include "engine/sim/surface.h"

namespace dyret {

NewRunDialog::NewRunDialog(const QString& runs_folder, QWidget* parent)
    : QDialog(parent),
      runs_folder_(runs_folder),
      base_(new QComboBox(this)),
      population_(new QSpinBox(this)),
      generations_(new QSpinBox(this)),
      seed_(new QSpinBox(this)),
      threads_(new QSpinBox(this)),
      protocol_(new QComboBox(this)),
      surface_(new QComboBox(this)),
      voltage_(new QDoubleSpinBox(this)),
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

  population_->setRange(2, 10000);
  generations_->setRange(1, 100000);
  seed_->setRange(0, 2147483647);
  threads_->setRange(1, std::max(1, QThread::idealThreadCount()));
  threads_->setToolTip(tr("Results do not depend on the thread count"));
  for (const char* name : {"p1", "p3", "p4", "final"}) {
    protocol_->addItem(name);
  }
  for (const Surface& s : surfacePresets()) {
    surface_->addItem(QString::fromStdString(s.name));
  }
  voltage_->setRange(kMinSupplyV, kMaxSupplyV);
  voltage_->setDecimals(1);
  voltage_->setSingleStep(0.1);
  voltage_->setSuffix(" V");
  auto* browse_run = new QPushButton(tr("Save as..."), this);
  auto* run_row = new QHBoxLayout;
  run_row->addWidget(run_path_, 1);
  run_row->addWidget(browse_run);
  error_->setStyleSheet("color: #c0392b;");
  error_->setWordWrap(true);

  auto* form = new QFormLayout;
  form->addRow(tr("Based on"), base_row);
  form->addRow(tr("Population"), population_);
  form->addRow(tr("Generations"), generations_);
  form->addRow(tr("Seed"), seed_);
  form->addRow(tr("Threads"), threads_);
  form->addRow(tr("Protocol"), protocol_);
  form->addRow(tr("Surface"), surface_);
  form->addRow(tr("Voltage"), voltage_);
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
  connect(population_, qOverload<int>(&QSpinBox::valueChanged), this, &NewRunDialog::updateSummary);
  connect(generations_, qOverload<int>(&QSpinBox::valueChanged), this,
          &NewRunDialog::updateSummary);
  if (base_->count() > 0) {
    setBase(base_->itemData(0).toString());
  }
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
    population_->setValue(base_population_);
    generations_->setValue(c.generations);
    seed_->setValue(int(std::min<std::uint64_t>(c.seed, 2147483647)));
    threads_->setValue(c.threads);
    protocol_->setCurrentText(QString::fromStdString(c.protocol));
    if (surface_->findText(QString::fromStdString(c.surface.name)) < 0) {
      surface_->addItem(QString::fromStdString(c.surface.name));
    }
    surface_->setCurrentText(QString::fromStdString(c.surface.name));
    base_surface_ = surface_->currentText();
    voltage_->setValue(c.voltage_v);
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
  summary_->setText(tr("%1 evaluations").arg(qint64(population_->value()) * generations_->value()));
}

void NewRunDialog::accept() {
  error_->clear();
  std::vector<ConfigOverride> changes{
      {"generations", std::to_string(generations_->value())},
      {"evaluations", std::nullopt},  // generations decide the budget from here on
      {"seed", std::to_string(seed_->value())},
      {"threads", std::to_string(threads_->value())},
      {"protocol", protocol_->currentText().toStdString()},
      {"voltage", QString::number(voltage_->value(), 'f', 1).toStdString()},
  };
  // A surface may be a file in the base config; keep it unless another one was chosen.
  if (surface_->currentText() != base_surface_) {
    changes.push_back({"surface", surface_->currentText().toStdString()});
  }
  if (population_->value() != base_population_) {
    changes.push_back({"population", std::to_string(population_->value())});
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
