#include "app/workbench/terrain_dock.h"

#include <QComboBox>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <map>

#include "app/workbench/metatypes.h"
#include "app/workbench/terrain_worker.h"
#include "engine/adaptation/baseline.h"
#include "engine/gait/conservative_individual.h"
#include "engine/io/course_file.h"
#include "widgets/cot_heat_map.h"
#include "widgets/terrain_features_plot.h"

namespace dyret {

namespace {

QString cellText(GridCell c) {
  return QStringLiteral("%1 / %2").arg(c.femurExtensionMm(), 0, 'f', 1).arg(c.tibiaExtensionMm());
}

QString optionalText(const std::optional<double>& v, int decimals) {
  return v ? QString::number(*v, 'f', decimals) : QStringLiteral("-");
}

}  // namespace

TerrainDock::TerrainDock(QWidget* parent) : QWidget(parent) {
  registerWorkbenchMetaTypes();
  auto* layout = new QVBoxLayout(this);

  auto* baseline_row = new QHBoxLayout;
  baseline_label_ = new QLabel(tr("No baseline"), this);
  baseline_label_->setObjectName("baselineLabel");
  auto* open = new QPushButton(tr("Open baseline…"), this);
  surfaces_ = new QLineEdit(QStringLiteral("concrete,sand,gravel"), this);
  surfaces_->setObjectName("baselineSurfaces");
  surfaces_->setToolTip(tr("Surfaces of the baseline: presets or surface files, comma-separated"));
  seeds_ = new QSpinBox(this);
  seeds_->setRange(1, 100);
  seeds_->setValue(3);
  seeds_->setPrefix(tr("seeds "));
  walk_baseline_ = new QPushButton(tr("Walk baseline…"), this);
  walk_baseline_->setObjectName("walkBaseline");
  walk_baseline_->setToolTip(
      tr("Walk the conservative individual on every cell of the 5 x 5 grid on each surface "
         "(dyret-2019, 15 s walks), into a baseline file; an existing file of the same is "
         "resumed"));
  baseline_row->addWidget(new QLabel(tr("Baseline:"), this));
  baseline_row->addWidget(baseline_label_, 1);
  baseline_row->addWidget(open);
  baseline_row->addWidget(surfaces_);
  baseline_row->addWidget(seeds_);
  baseline_row->addWidget(walk_baseline_);
  layout->addLayout(baseline_row);

  auto* run_row = new QHBoxLayout;
  course_ = new QComboBox(this);
  course_->setObjectName("course");
  for (const std::string& name : bundledCourseNames()) {
    course_->addItem(QString::fromStdString(name), QString::fromStdString(name));
  }
  course_->addItem(tr("Course file…"));
  policy_ = new QComboBox(this);
  policy_->setObjectName("policy");
  policy_->addItem(tr("adaptive"), int(AdaptationPolicy::kAdaptive));
  policy_->addItem(tr("static"), int(AdaptationPolicy::kStatic));
  policy_->addItem(tr("oracle"), int(AdaptationPolicy::kOracle));
  seed_ = new QSpinBox(this);
  seed_->setRange(1, 1000000);
  seed_->setPrefix(tr("seed "));
  adapt_ = new QPushButton(tr("Adapt"), this);
  adapt_->setObjectName("adapt");
  adapt_->setEnabled(false);
  stop_ = new QPushButton(tr("Stop"), this);
  stop_->setEnabled(false);
  map_at_ = new QComboBox(this);
  map_at_->setObjectName("mapAt");
  map_at_->setToolTip(tr("The terrain the map is shown for (selecting a walk shows its own)"));
  progress_ = new QProgressBar(this);
  progress_->setMaximumWidth(200);
  progress_->setVisible(false);
  run_row->addWidget(new QLabel(tr("Course"), this));
  run_row->addWidget(course_);
  run_row->addWidget(policy_);
  run_row->addWidget(seed_);
  run_row->addWidget(adapt_);
  run_row->addWidget(stop_);
  run_row->addSpacing(16);
  run_row->addWidget(new QLabel(tr("Map at"), this));
  run_row->addWidget(map_at_, 1);
  run_row->addWidget(progress_);
  layout->addLayout(run_row);

  auto* splitter = new QSplitter(Qt::Horizontal, this);
  heat_map_ = new CotHeatMap(splitter);
  features_ = new TerrainFeaturesPlot(splitter);
  table_ = new QTableWidget(0, 8, splitter);
  table_->setHorizontalHeaderLabels({tr("walk"), tr("at (m)"), tr("surface"), tr("femur / tibia"),
                                     tr("roughness"), tr("hardness"), tr("COT"), tr("next")});
  table_->verticalHeader()->hide();
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  splitter->addWidget(heat_map_);
  splitter->addWidget(features_);
  splitter->addWidget(table_);
  splitter->setStretchFactor(0, 4);
  splitter->setStretchFactor(1, 4);
  splitter->setStretchFactor(2, 3);
  splitter->setSizes({420, 420, 330});
  layout->addWidget(splitter, 1);
  status_ = new QLabel(tr("Open or walk a baseline, then adapt on a course."), this);
  status_->setObjectName("terrainStatus");
  layout->addWidget(status_);

  worker_ = new TerrainWorker;
  worker_->moveToThread(&thread_);
  connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
  thread_.start();

  connect(open, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open baseline"), QString(),
                                                      tr("Baseline files (*.db);;All files (*)"));
    if (!path.isEmpty()) {
      openBaseline(path);
    }
  });
  connect(walk_baseline_, &QPushButton::clicked, this, [this] {
    const QString out = QFileDialog::getSaveFileName(
        this, tr("Baseline file to walk into"), QStringLiteral("baseline.db"),
        tr("Baseline files (*.db)"), nullptr, QFileDialog::DontConfirmOverwrite);
    if (out.isEmpty()) {
      return;
    }
    worker_->prepare();
    setRunning(true);
    progress_->setVisible(true);
    status_->setText(tr("Walking the baseline into %1…").arg(out));
    QMetaObject::invokeMethod(worker_, "walkBaseline", Qt::QueuedConnection,
                              Q_ARG(QString, surfaces_->text()), Q_ARG(int, seeds_->value()),
                              Q_ARG(QString, out),
                              Q_ARG(int, std::max(1, QThread::idealThreadCount())));
  });
  connect(adapt_, &QPushButton::clicked, this, [this] {
    QString course = course_->currentData().toString();
    if (course.isEmpty()) {
      course = QFileDialog::getOpenFileName(this, tr("Open course"), QString(),
                                            tr("Course files (*.yaml);;All files (*)"));
      if (course.isEmpty()) {
        return;
      }
    }
    startAdaptation(course, static_cast<AdaptationPolicy>(policy_->currentData().toInt()),
                    seed_->value());
  });
  connect(stop_, &QPushButton::clicked, this, &TerrainDock::stop);
  connect(map_at_, qOverload<int>(&QComboBox::activated), this, &TerrainDock::showSurfaceMeans);
  connect(table_, &QTableWidget::currentCellChanged, this,
          [this](int row, int, int, int) { showWalk(row); });
  connect(heat_map_, &CotHeatMap::cellClicked, this, [this](int index) {
    const GridCell cell = GridCell::ofIndex(index);
    // The baseline's gait frequency and robot (before one is open: the robot of P6's walks).
    const double frequency_hz = baseline_plan_ ? baseline_plan_->frequency_hz : 0.25;
    const MorphologyLimits limits =
        baseline_plan_ ? baseline_plan_->robot.limits : MorphologyLimits{{0.0, 50.0}, {0.0, 95.0}};
    emit candidateRequested(
        conservativeIndividualFor(cell.femurExtensionMm(), cell.tibiaExtensionMm(), frequency_hz),
        Morphology::uniform(cell.femurExtensionMm(), cell.tibiaExtensionMm(), limits),
        tr("the conservative individual on femur/tibia %1 mm").arg(cellText(cell)));
  });

  connect(worker_, &TerrainWorker::baselineProgress, this, [this](int done, int total) {
    progress_->setRange(0, total);
    progress_->setValue(done);
  });
  connect(worker_, &TerrainWorker::baselineFinished, this,
          [this](const QString& path, bool complete) {
            setRunning(false);
            progress_->setVisible(false);
            openBaseline(path);
            if (!complete) {
              status_->setText(tr("Baseline stopped before its end: walk it again to resume."));
            }
          });
  connect(worker_, &TerrainWorker::adaptationStarted, this,
          [this](const QString& course, double length_m, int start_cell) {
            start_cell_ = GridCell::ofIndex(start_cell);
            progress_->setRange(0, static_cast<int>(length_m * 100));
            progress_->setValue(0);
            progress_->setVisible(true);
            status_->setText(tr("Adapting on %1 (%2 m) from femur/tibia %3 mm…")
                                 .arg(course)
                                 .arg(length_m, 0, 'f', 1)
                                 .arg(cellText(*start_cell_)));
          });
  connect(worker_, &TerrainWorker::iterationDone, this, &TerrainDock::addIteration);
  connect(worker_, &TerrainWorker::adaptationFinished, this, [this](const QString& summary) {
    setRunning(false);
    progress_->setVisible(false);
    status_->setText(summary);
    emit adaptationFinished(summary);
  });
  connect(worker_, &TerrainWorker::failed, this, [this](const QString& text) {
    setRunning(false);
    progress_->setVisible(false);
    status_->setText(text);
    emit message(text);
  });
}

TerrainDock::~TerrainDock() {
  worker_->requestStop();
  thread_.quit();
  thread_.wait();
}

void TerrainDock::setRunning(bool running) {
  running_ = running;
  adapt_->setEnabled(!running && !baseline_path_.isEmpty());
  walk_baseline_->setEnabled(!running);
  stop_->setEnabled(running);
  emit runningChanged(running);
}

void TerrainDock::stop() {
  worker_->requestStop();
  status_->setText(tr("Stopping after the walk in progress…"));
}

bool TerrainDock::openBaseline(const QString& path) {
  try {
    const auto store = BaselineStore::open(path.toStdString());
    baseline_walks_ = store->walks();
    baseline_plan_ = planOfBaseline(store->manifest(), path.toStdString());
  } catch (const std::exception& e) {
    status_->setText(QString::fromStdString(e.what()));
    emit message(QString::fromStdString(e.what()));
    return false;
  }
  baseline_path_ = path;
  baseline_map_ = baselineModel(baseline_walks_);
  // Each surface's mean features over its upright walks: where the map is shown at first.
  std::map<std::string, std::pair<SurfaceMeans, int>> sums;
  for (const BaselineWalk& w : baseline_walks_) {
    if (w.status == "ok" && w.cost_of_transport) {
      auto& [means, n] = sums[w.surface];
      means.surface = w.surface;
      means.roughness += w.roughness_mse_mm2;
      means.hardness += w.hardness;
      ++n;
    }
  }
  surface_means_.clear();
  map_at_->clear();
  for (auto& [name, entry] : sums) {
    SurfaceMeans m = entry.first;
    m.roughness /= entry.second;
    m.hardness /= entry.second;
    surface_means_.push_back(m);
    map_at_->addItem(tr("%1's terrain (roughness %2 mm², hardness %3 N)")
                         .arg(QString::fromStdString(name))
                         .arg(m.roughness, 0, 'f', 1)
                         .arg(m.hardness, 0, 'f', 0));
  }
  baseline_label_->setText(tr("%1: %2 walks").arg(path).arg(baseline_walks_.size()));
  adapt_->setEnabled(!running_);
  status_->setText(tr("Baseline of %1 walks on %2 surfaces.")
                       .arg(baseline_walks_.size())
                       .arg(surface_means_.size()));
  if (!surface_means_.empty()) {
    showSurfaceMeans(0);
  }
  return true;
}

void TerrainDock::showSurfaceMeans(int index) {
  if (index < 0 || index >= static_cast<int>(surface_means_.size())) {
    return;
  }
  const SurfaceMeans& m = surface_means_[static_cast<std::size_t>(index)];
  CotHeatMapData shown = heat_map_->data();
  shown.predictions = baseline_map_.predict(m.roughness, m.hardness);
  shown.caption = tr("Predicted COT ± sd of the mean on %1's terrain (the baseline's map)")
                     .arg(QString::fromStdString(m.surface));
  heat_map_->setData(shown);
}

void TerrainDock::startAdaptation(const QString& course, AdaptationPolicy policy, qint64 seed) {
  if (baseline_path_.isEmpty() || running_) {
    return;
  }
  if (const int index = course_->findData(course); index >= 0) {
    course_->setCurrentIndex(index);
  }
  policy_->setCurrentIndex(policy_->findData(int(policy)));
  seed_->setValue(static_cast<int>(seed));
  iterations_.clear();
  table_->setRowCount(0);
  features_->setFeatures({});
  running_policy_ = policy;
  start_cell_.reset();
  heat_map_->setData({baseline_map_.predict(0, 0), std::nullopt, std::nullopt, {}, QString()});
  worker_->prepare();
  setRunning(true);
  status_->setText(tr("Starting…"));
  QMetaObject::invokeMethod(worker_, "adapt", Qt::QueuedConnection, Q_ARG(QString, baseline_path_),
                            Q_ARG(QString, course), Q_ARG(int, int(policy)), Q_ARG(qint64, seed));
}

void TerrainDock::addIteration(const AdaptationIteration& it) {
  iterations_.push_back(it);
  const int row = table_->rowCount();
  table_->insertRow(row);
  const QStringList cells = {
      QString::number(it.iteration),
      QString::number(it.start_m, 'f', 2),
      QString::fromStdString(it.surface),
      cellText(it.cell),
      optionalText(it.measured.roughness_mse_mm2, 1),
      optionalText(it.measured.hardness, 0),
      it.measured.fell ? tr("fell") : optionalText(it.measured.cost_of_transport, 2),
      it.next == it.cell ? tr("stay") : cellText(it.next)};
  for (int c = 0; c < cells.size(); ++c) {
    table_->setItem(row, c, new QTableWidgetItem(cells[c]));
  }
  const double end_m = it.start_m + it.measured.distance_m + it.transition_distance_m;
  progress_->setValue(std::min(progress_->maximum(), static_cast<int>(end_m * 100)));
  table_->setCurrentCell(row, 0);  // shows the walk
}

void TerrainDock::showWalk(int index) {
  if (index < 0 || index >= static_cast<int>(iterations_.size())) {
    return;
  }
  // The map as the loop queried it after this walk: the baseline and the walks before it
  // (the adaptive run learns from each walk; the others only walk).
  CotMapModel map = baseline_map_;
  std::vector<SensedFeatures> features;
  double time_s = 0.0;
  for (int k = 0; k < static_cast<int>(iterations_.size()); ++k) {
    const AdaptationIteration& it = iterations_[static_cast<std::size_t>(k)];
    features.push_back(
        {time_s, it.measured.roughness_mse_mm2.value_or(0.0), it.measured.hardness.value_or(0.0)});
    time_s += it.measured.duration_s + it.transition_s;
    if (k < index && running_policy_ == AdaptationPolicy::kAdaptive &&
        it.measured.cost_of_transport) {
      map.add(it.cell, {it.measured.roughness_mse_mm2.value_or(0.0),
                        it.measured.hardness.value_or(0.0), *it.measured.cost_of_transport});
    }
  }
  const AdaptationIteration& it = iterations_[static_cast<std::size_t>(index)];
  CotHeatMapData shown;
  const double roughness = it.measured.roughness_mse_mm2.value_or(0.0);
  const double hardness = it.measured.hardness.value_or(0.0);
  shown.predictions = map.predict(roughness, hardness);
  shown.current = it.cell;
  shown.next = it.next;
  for (int k = 0; k <= index; ++k) {
    shown.path.push_back(iterations_[static_cast<std::size_t>(k)].cell);
  }
  shown.path.push_back(it.next);
  shown.caption = tr("Walk %1 on %2: roughness %3 mm², hardness %4 N, measured COT %5")
                     .arg(it.iteration)
                     .arg(QString::fromStdString(it.surface))
                     .arg(roughness, 0, 'f', 1)
                     .arg(hardness, 0, 'f', 0)
                     .arg(optionalText(it.measured.cost_of_transport, 2));
  heat_map_->setData(shown);
  features_->setFeatures(features, static_cast<std::size_t>(index));
}

}  // namespace dyret
