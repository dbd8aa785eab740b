#include "app/workbench/main_window.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QLabel>
#include <QMenuBar>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>

#include "app/workbench/campaign_dock.h"
#include "app/workbench/evolution_dock.h"
#include "app/workbench/editor_edit_command.h"
#include "app/workbench/robot_dock.h"
#include "app/workbench/simulation_worker.h"
#include "app/workbench/terrain_dock.h"
#include "engine/core/build_info.h"
#include "engine/core/error.h"
#include "engine/gait/gait_fields.h"
#include "engine/io/course_file.h"
#include "engine/io/gait_file.h"
#include "engine/io/gait_robot.h"
#include "engine/io/robot_revision_file.h"
#include "engine/store/individual_export.h"
#include "engine/kinematics/gait_analysis.h"
#include "engine/model/morphology.h"
#include "engine/model/supply_voltage.h"
#include "engine/model/urdf_loader.h"
#include "widgets/feasibility_panel.h"
#include "widgets/gait_panel.h"
#include "widgets/morphology_panel.h"
#include "widgets/robot_summary_widget.h"
#include "widgets/robot_view.h"
#include "widgets/spline_editor.h"

#include <QMessageBox>
#include <QUndoStack>

#include "widgets/pareto_plot.h"

namespace dyret {

template <typename Change>
void MainWindow::onSimulation(Change change) {
  if (worker_ != nullptr) {
    QMetaObject::invokeMethod(
        worker_, [w = worker_, change] { change(*w); }, Qt::QueuedConnection);
  }
}

namespace {
/// Bump when the docks change, so an old saved layout is not restored onto new widgets.
constexpr int kLayoutVersion = 3;

QString rotorsTip() {
  return QObject::tr(
      "The servos' rotor inertia in the joints: the walk converges with the time "
      "step; off by default, as the shipped calibration was fitted without it");
}
}  // namespace

MainWindow::MainWindow(const QString& urdf_path, const RobotRevision& robot, QWidget* parent)
    : QMainWindow(parent), summary_(new RobotSummaryWidget(this)), revision_(robot) {
  registerWorkbenchMetaTypes();
  resize(1600, 1000);
  QMenu* file_menu = menuBar()->addMenu(tr("&File"));
  QAction* open_gait = file_menu->addAction(tr("&Open gait file..."));
  open_gait->setShortcut(QKeySequence::Open);
  connect(open_gait, &QAction::triggered, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open gait file"), QString(),
                                                      tr("Gait files (*.yaml *.yml *.json)"));
    if (!path.isEmpty()) {
      openGaitFile(path);
    }
  });
  undo_ = new QUndoStack(this);
  QMenu* edit_menu = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = undo_->createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = undo_->createRedoAction(this, tr("&Redo"));
  redo->setShortcut(QKeySequence::Redo);
  edit_menu->addAction(undo);
  edit_menu->addAction(redo);
  QAction* open_run = file_menu->addAction(tr("Open &run..."));
  connect(open_run, &QAction::triggered, this, [this] {
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Open run"), QString(), tr("Runs (*.db)"));
    if (!path.isEmpty()) {
      openRun(path);
    }
  });
  QAction* open_campaign = file_menu->addAction(tr("Open &campaign..."));
  connect(open_campaign, &QAction::triggered, this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Open campaign folder"));
    if (!dir.isEmpty()) {
      openCampaign(dir);
    }
  });
  QAction* save_gait = file_menu->addAction(tr("&Export gait..."));
  save_gait->setShortcut(QKeySequence::Save);
  connect(save_gait, &QAction::triggered, this, &MainWindow::saveGait);
  QAction* save_view = file_menu->addAction(tr("Save 3D &view..."));
  connect(save_view, &QAction::triggered, this, [this] {
    const QString path =
        QFileDialog::getSaveFileName(this, tr("Save 3D view"), "view.png", tr("PNG (*.png)"));
    if (!path.isEmpty() && view_ != nullptr) {
      statusBar()->showMessage(view_->grab().save(path)
                                   ? tr("Saved %1").arg(path)
                                   : tr("Cannot write %1").arg(path));
    }
  });
  QAction* save_plots = file_menu->addAction(tr("Export &plots..."));
  connect(save_plots, &QAction::triggered, this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Export plots"), "front.svg",
                                                      tr("SVG (*.svg);;PNG (*.png)"));
    if (!path.isEmpty() && evolution_ != nullptr) {
      const QStringList written = evolution_->plot()->exportTo(path);
      statusBar()->showMessage(written.isEmpty() ? tr("Cannot export %1 (.svg or .png)").arg(path)
                                                 : tr("Exported %1").arg(written.join(", ")));
    }
  });
  recent_menu_ = file_menu->addMenu(tr("Recent runs"));
  updateRecentRuns();
  file_menu->addSeparator();
  QAction* quit = file_menu->addAction(tr("&Quit"));
  quit->setShortcut(QKeySequence::Quit);
  connect(quit, &QAction::triggered, this, &QWidget::close);

  view_menu_ = menuBar()->addMenu(tr("&View"));
  QMenu* help_menu = menuBar()->addMenu(tr("&Help"));
  QAction* shortcuts = help_menu->addAction(tr("&Keyboard shortcuts"));
  shortcuts->setShortcut(QKeySequence::HelpContents);  // F1
  connect(shortcuts, &QAction::triggered, this, &MainWindow::showShortcuts);
  connect(help_menu->addAction(tr("&About")), &QAction::triggered, this, [this] {
    QMessageBox::about(this, tr("About DyRET Workbench"),
                       tr("<b>DyRET Workbench %1</b><p>Design, evolve and supervise gaits and leg "
                          "lengths of the DyRET "
                          "quadruped.</p><p>Qt %2; %3</p>")
                           .arg(DYRET_VERSION, qVersion(), QString::fromStdString(buildInfo())));
  });
  try {
    robot_ = std::make_unique<RobotModel>(loadRobotModel(urdf_path.toStdString()));
  } catch (const Error& e) {
    setWindowTitle(tr("DyRET Workbench"));
    setCentralWidget(summary_);
    statusBar()->showMessage(QString::fromStdString(e.what()));
    return;
  }
  summary_->showRobot(*robot_, Morphology{}, urdf_path);
  updateTitle();
  view_ = new RobotView(this);
  setCentralWidget(view_);
  buildDocks();
  buildToolBar();
  view_menu_->addSeparator();
  QAction* reset_layout = view_menu_->addAction(tr("&Reset layout"));
  connect(reset_layout, &QAction::triggered, this, &MainWindow::resetLayout);
  default_layout_ = saveState(kLayoutVersion);  // as built, before a saved layout is restored
  startSimulation();
  editorChanged();
  statusBar()->showMessage(tr("Simulation: %1 (%2) on lab-carpet")
                               .arg(QString::fromStdString(robot_->name()),
                                    QString::fromStdString(revision_.name)));
  QSettings settings;
  restoreGeometry(settings.value("window/geometry").toByteArray());
  restoreState(settings.value("window/state").toByteArray(), kLayoutVersion);
}

MainWindow::~MainWindow() {
  simulation_thread_.quit();
  simulation_thread_.wait();
}

void MainWindow::updateTitle() {
  QString calibrated;
  if (calibration_) {
    calibrated = calibration_->robot == revision_.name
                     ? tr(", calibrated: %1").arg(calibration_source_)
                     : tr(", calibration for %1 not used")
                           .arg(QString::fromStdString(calibration_->robot));
  }
  setWindowTitle(tr("DyRET Workbench — %1 (%2)%3")
                     .arg(QString::fromStdString(robot_ ? robot_->name() : std::string("?")),
                          QString::fromStdString(revision_.name), calibrated));
}

void MainWindow::setCalibration(const std::optional<Calibration>& calibration,
                                const QString& source) {
  calibration_ = calibration;
  calibration_source_ = source;
  pushCalibration();
}

void MainWindow::pushCalibration() {
  const bool fits = calibration_ && calibration_->robot == revision_.name;
  const std::optional<Calibration> live = fits ? calibration_ : std::nullopt;
  // A calibration fitted with (or without) the rotors decides them: the toggle shows its choice.
  if (rotors_ != nullptr) {
    const bool decided = live && live->servo_rotor_inertia;
    if (decided) {
      rotors_->setChecked(*live->servo_rotor_inertia);  // the worker follows it, as a click would
    }
    rotors_->setEnabled(!decided);
    rotors_->setToolTip(decided ? tr("Servo rotor inertia: set by the calibration") : rotorsTip());
  }
  onSimulation([live](SimulationWorker& w) { w.setCalibration(live); });
  if (evolution_ != nullptr) {
    evolution_->setCalibration(calibration_);
  }
  updateTitle();
}

void MainWindow::setRobotRevision(const RobotRevision& revision) {
  revision_ = revision;
  if (robot_choice_ != nullptr) {
    if (robot_choice_->findText(QString::fromStdString(revision.name)) < 0)
      robot_choice_->addItem(QString::fromStdString(revision.name));
    robot_choice_->setCurrentText(QString::fromStdString(revision.name));
  }
  updateTitle();
  if (morphology_panel_ == nullptr)
    return;
  morphology_panel_->setLimits(revision.limits);
  gait_panel_->setFixedLiftDuration(revision.rules.fixed_lift_duration);
  spline_->setFixedLiftDuration(revision.rules.fixed_lift_duration);
  shown_morphology_ = morphology_panel_->morphology();
  // Earlier edits were made within the other robot's ranges: they do not undo onto this one.
  undo_->clear();
  const Candidate candidate =
      revision_.candidate(gait_panel_->gait(), morphology_panel_->morphology());
  const SimConfig config = liveConfig();
  onSimulation([candidate, config](SimulationWorker& w) { w.setRobot(candidate, config); });
  pushCalibration();  // it fits this robot or not
  editorChanged();
  statusBar()->showMessage(tr("Robot: %1").arg(QString::fromStdString(revision.name)));
}

void MainWindow::resetLayout() {
  for (QDockWidget* d : findChildren<QDockWidget*>()) {
    d->setFloating(false);
    d->show();
  }
  restoreState(default_layout_, kLayoutVersion);
  statusBar()->showMessage(tr("Layout reset"));
}

QString MainWindow::shortcutsText() {
  return tr("<table>"
            "<tr><th colspan=2 align=left>Simulation</th></tr>"
            "<tr><td>Space</td><td>pause / play</td></tr>"
            "<tr><td>.</td><td>one step while paused</td></tr>"
            "<tr><td>Ctrl+R</td><td>reset the robot (after a fall)</td></tr>"
            "<tr><td>mouse drag / wheel</td><td>orbit / zoom the 3D view</td></tr>"
            "<tr><th colspan=2 align=left>Editor</th></tr>"
            "<tr><td>Ctrl+Z / Ctrl+Shift+Z</td><td>undo / redo an edit (gait, control point, "
            "leg lengths)</td></tr>"
            "<tr><td>Enter</td><td>take a typed value</td></tr>"
            "<tr><th colspan=2 align=left>Files</th></tr>"
            "<tr><td>Ctrl+O</td><td>open a gait file</td></tr>"
            "<tr><td>Ctrl+S</td><td>export the gait</td></tr>"
            "<tr><td>Ctrl+Q</td><td>quit</td></tr>"
            "<tr><th colspan=2 align=left>Robot supervisor (during a robot run)</th></tr>"
            "<tr><td>Esc</td><td><b>E-STOP: torque off</b></td></tr>"
            "<tr><td>Return</td><td>Ready (or attach the note being typed)</td></tr>"
            "<tr><td>F</td><td>the robot fell</td></tr>"
            "<tr><td>R / S / D</td><td>after a fall: retry / score as fallen / discard</td></tr>"
            "<tr><td>U</td><td>resume after a problem</td></tr>"
            "<tr><th colspan=2 align=left>Help</th></tr>"
            "<tr><td>F1</td><td>this list</td></tr>"
            "</table>");
}

void MainWindow::showShortcuts() {
  auto* box = new QMessageBox(QMessageBox::NoIcon, tr("Keyboard shortcuts"), shortcutsText(),
                              QMessageBox::Close, this);
  box->setObjectName("shortcuts");
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
}

void MainWindow::closeEvent(QCloseEvent* event) {
  QSettings settings;
  settings.setValue("window/geometry", saveGeometry());
  settings.setValue("window/state", saveState(kLayoutVersion));
  event->accept();
}

void MainWindow::buildDocks() {
  const auto dock = [this](const QString& title, QWidget* widget, Qt::DockWidgetArea area,
                           bool scrolled = true) {
    auto* d = new QDockWidget(title, this);
    d->setObjectName(title);
    if (scrolled) {
      auto* scroll = new QScrollArea(d);
      scroll->setWidget(widget);
      scroll->setWidgetResizable(true);
      d->setWidget(scroll);
    } else {
      d->setWidget(widget);  // it scrolls what may scroll itself
    }
    addDockWidget(area, d);
    view_menu_->addAction(d->toggleViewAction());
    return d;
  };
  gait_panel_ = new GaitPanel;
  gait_panel_->setFixedLiftDuration(revision_.rules.fixed_lift_duration);
  morphology_panel_ = new MorphologyPanel(revision_.limits);
  for (const Joint& joint : robot_->joints()) {
    if (joint.type == Joint::Type::kPrismatic && joint.velocity > 0.0) {
      morphology_panel_->setActuatorSpeed(1000.0 * joint.velocity);
      break;
    }
  }
  feasibility_ = new FeasibilityPanel;
  spline_ = new SplineEditor;
  spline_->setFixedLiftDuration(revision_.rules.fixed_lift_duration);
  auto* gait_dock = dock(tr("Gait"), gait_panel_, Qt::RightDockWidgetArea);
  gait_dock->setMinimumWidth(420);
  dock(tr("Morphology"), morphology_panel_, Qt::RightDockWidgetArea);
  dock(tr("Foot path"), spline_, Qt::LeftDockWidgetArea)->setMinimumWidth(430);
  evolution_ = new EvolutionDock;
  auto* feasibility_dock = dock(tr("Feasibility"), feasibility_, Qt::BottomDockWidgetArea);
  auto* robot_dock = dock(tr("Robot"), summary_, Qt::BottomDockWidgetArea);
  // Plots shrink with their dock; in a scroll area they would be cut instead.
  auto* evolution_dock = dock(tr("Evolution"), evolution_, Qt::BottomDockWidgetArea, false);
  evolution_dock->setMinimumHeight(330);
  tabifyDockWidget(feasibility_dock, robot_dock);
  robot_supervisor_ = new RobotDock;
  // The supervisor's safety bar (E-STOP) must never scroll away: the panel scrolls its body only.
  auto* supervisor_dock =
      dock(tr("Robot supervisor"), robot_supervisor_, Qt::BottomDockWidgetArea, false);
  tabifyDockWidget(evolution_dock, supervisor_dock);
  campaign_ = new CampaignDock;
  campaign_dock_ = dock(tr("Campaign"), campaign_, Qt::BottomDockWidgetArea, false);
  tabifyDockWidget(evolution_dock, campaign_dock_);
  terrain_ = new TerrainDock;
  terrain_dock_ = dock(tr("Terrain"), terrain_, Qt::BottomDockWidgetArea, false);
  tabifyDockWidget(evolution_dock, terrain_dock_);
  connect(terrain_, &TerrainDock::message, this,
          [this](const QString& text) { statusBar()->showMessage(text); });
  connect(terrain_, &TerrainDock::candidateRequested, this,
          [this](const GaitParams& gait, const Morphology& morphology, const QString& label) {
            loadCandidate(gait, morphology);
            statusBar()->showMessage(tr("Playing %1").arg(label));
          });
  evolution_dock_ = evolution_dock;
  evolution_dock->raise();
  connect(campaign_, &CampaignDock::openRunRequested, this, [this](const QString& path) {
    openRun(path);
    evolution_dock_->show();
    evolution_dock_->raise();
  });
  connect(campaign_, &CampaignDock::message, this,
          [this](const QString& text) { statusBar()->showMessage(text); });
  connect(robot_supervisor_, &RobotDock::runningChanged, this, [this, supervisor_dock](bool on) {
    evolution_->setRobotRunActive(on);
    if (on) {
      supervisor_dock->show();
      supervisor_dock->raise();  // a robot run: the operator's panel and its E-STOP in sight
    }
  });
  connect(evolution_, &EvolutionDock::runStarted, this, &MainWindow::rememberRun);
  connect(robot_supervisor_, &RobotDock::runOpened, this, [this](const QString& path) {
    rememberRun(path);
    // Give the run a moment to create its file; the dock refreshes every second after.
    QTimer::singleShot(1500, this, [this, path] { evolution_->openRun(path); });
  });
  connect(robot_supervisor_, &RobotDock::message, this,
          [this](const QString& text) { statusBar()->showMessage(text); });
  // During a robot run the 3D view shows the robot as measured and the leg sliders follow it.
  connect(robot_supervisor_, &RobotDock::robotScene, this,
          [this](const SceneSnapshot& scene, const LiveReadout& readout) {
            showing_robot_ = true;
            view_->showScene(scene, readout);
            try {
              morphology_panel_->setMorphology(
                  Morphology::perLeg(readout.extensions, MorphologyLimits::fromModel(*robot_)));
            } catch (const Error&) {
            }
            morphology_panel_->setMeasured(readout.extensions, readout.time_s);
          });
  connect(robot_supervisor_, &RobotDock::runFinished, this, [this] { showing_robot_ = false; });
  feasibility_dock->raise();
  resizeDocks({feasibility_dock, evolution_dock}, {420, 980}, Qt::Horizontal);
  // Whole plots at 1600 x 1000: the bottom row gets the height the Pareto plot needs.
  resizeDocks({evolution_dock}, {440}, Qt::Vertical);
  const auto apply = [this](const EditorState& state) {
    showGait(state.gait);
    shown_morphology_ = state.morphology;
    morphology_panel_->setMorphology(state.morphology);
    editorChanged();
  };
  connect(gait_panel_, &GaitPanel::gaitChanged, this, [this, apply](const GaitParams& gait) {
    const QString field = gait_panel_->lastEditedField();
    undo_->push(new EditorEditCommand({shown_gait_, shown_morphology_}, {gait, shown_morphology_},
                                      "gait." + field, tr("change %1").arg(field), apply));
    shown_gait_ = gait;
    spline_->setGait(gait);
    editorChanged();
  });
  connect(gait_panel_, &GaitPanel::note, this,
          [this](const QString& text) { statusBar()->showMessage(text, 8000); });
  connect(evolution_, &EvolutionDock::message, this,
          [this](const QString& text) { statusBar()->showMessage(text); });
  connect(evolution_, &EvolutionDock::candidateSelected, this,
          [this](const GaitParams& gait, const Morphology& morphology, const QString& label) {
            loaded_file_ = evolution_->selectedFile();
            // The run's robot walks its individuals.
            if (loaded_file_ && loaded_file_->robot && *loaded_file_->robot != revision_.name) {
              try {
                setRobotRevision(resolveRobotRevision(*loaded_file_->robot, "the run's robot"));
              } catch (const Error& e) {
                statusBar()->showMessage(QString::fromStdString(e.what()));
              }
            }
            loadCandidate(gait, morphology);
            statusBar()->showMessage(tr("Playing %1").arg(label));
          });
  connect(gait_panel_, &GaitPanel::complexityChanged, spline_, &SplineEditor::setComplexity);
  connect(spline_, &SplineEditor::gaitEdited, this, [this](const GaitParams& gait) {
    shown_gait_ = gait;
    gait_panel_->setGait(gait);
    editorChanged();
  });
  connect(spline_, &SplineEditor::editFinished, this,
          [this, apply](const GaitParams& before, const GaitParams& after) {
            undo_->push(new EditorEditCommand({before, shown_morphology_},
                                              {after, shown_morphology_}, "point",
                                              tr("move control point"), apply));
          });
  connect(morphology_panel_, &MorphologyPanel::morphologyChanged, this,
          [this, apply](const Morphology& morphology) {
            const QString control = morphology_panel_->lastEditedControl();
            undo_->push(new EditorEditCommand({shown_gait_, shown_morphology_},
                                              {shown_gait_, morphology}, "morphology." + control,
                                              tr("change %1").arg(control), apply));
            shown_morphology_ = morphology;
            editorChanged();
          });
}

void MainWindow::buildToolBar() {
  QToolBar* bar = addToolBar(tr("Simulation"));
  bar->setObjectName("simulation");
  play_ = bar->addAction(tr("Pause"));
  play_->setCheckable(true);
  play_->setShortcut(Qt::Key_Space);
  QAction* step = bar->addAction(tr("Step"));
  step->setShortcut(Qt::Key_Period);
  QAction* reset = bar->addAction(tr("Reset"));
  reset->setShortcut(QKeySequence(QStringLiteral("Ctrl+R")));
  QAction* walk = bar->addAction(tr("Walk"));
  walk->setCheckable(true);
  walk->setChecked(true);
  bar->addSeparator();
  auto* speed = new QComboBox(bar);
  for (double f : {0.25, 0.5, 1.0, 2.0, 4.0, 8.0}) {
    speed->addItem(QString("×%1").arg(f), f);
  }
  speed->setCurrentIndex(2);
  bar->addWidget(new QLabel(tr(" Speed "), bar));
  bar->addWidget(speed);
  surface_ = new QComboBox(bar);
  surface_->setObjectName("surface");
  for (const Surface& s : surfacePresets()) {
    surface_->addItem(QString::fromStdString(s.name));
  }
  // The bundled terrain courses after the surfaces: strips and boxes of several surfaces.
  surface_->insertSeparator(surface_->count());
  for (const std::string& name : bundledCourseNames()) {
    surface_->addItem(tr("course: %1").arg(QString::fromStdString(name)),
                      QString::fromStdString(name));
  }
  bar->addWidget(new QLabel(tr(" Surface "), bar));
  bar->addWidget(surface_);
  voltage_ = new QDoubleSpinBox(bar);
  voltage_->setRange(kMinSupplyV, kMaxSupplyV);
  voltage_->setSingleStep(0.1);
  voltage_->setValue(kNominalSupplyV);
  voltage_->setSuffix(" V");
  bar->addWidget(new QLabel(tr(" Voltage "), bar));
  bar->addWidget(voltage_);
  // The robot revision simulated and checked against (its servos, leg ranges, controller rules).
  robot_choice_ = new QComboBox(bar);
  robot_choice_->setObjectName("robot_revision");
  robot_choice_->setToolTip(tr("Robot revision: servos, leg-length ranges, the controller's "
                               "ground rule, rear-leg offset and pose rate"));
  for (const std::string& name : bundledRobotRevisions()) {
    robot_choice_->addItem(QString::fromStdString(name));
  }
  if (robot_choice_->findText(QString::fromStdString(revision_.name)) < 0) {
    robot_choice_->addItem(QString::fromStdString(revision_.name));  // a revision file
  }
  robot_choice_->setCurrentText(QString::fromStdString(revision_.name));
  bar->addWidget(new QLabel(tr(" Robot "), bar));
  bar->addWidget(robot_choice_);
  connect(robot_choice_, qOverload<int>(&QComboBox::activated), this, [this](int) {
    const std::string name = robot_choice_->currentText().toStdString();
    if (name == revision_.name)
      return;
    try {
      setRobotRevision(resolveRobotRevision(name, "Robot"));
    } catch (const Error& e) {
      statusBar()->showMessage(QString::fromStdString(e.what()));
    }
  });
  // The physics engine the live robot walks in (the engines this build has).
  physics_ = new QComboBox(bar);
  physics_->setObjectName("physics");
  physics_->setToolTip(tr("Physics engine of the live simulation"));
  for (PhysicsEngine engine : {PhysicsEngine::kBullet, PhysicsEngine::kMujoco}) {
    if (physicsEngineBuilt(engine)) {
      physics_->addItem(QString::fromStdString(physicsEngineName(engine)), int(engine));
    }
  }
  bar->addWidget(new QLabel(tr(" Physics "), bar));
  bar->addWidget(physics_);
  connect(physics_, qOverload<int>(&QComboBox::activated), this, [this](int index) {
    const auto engine = static_cast<PhysicsEngine>(physics_->itemData(index).toInt());
    onSimulation([engine](SimulationWorker& w) { w.setPhysics(engine); });
    statusBar()->showMessage(
        tr("Physics: %1").arg(QString::fromStdString(physicsEngineName(engine))));
  });
  // Off by default: every shipped calibration and table was measured without them.
  rotors_ = bar->addAction(tr("Rotors"));
  rotors_->setObjectName("rotor_inertia");
  rotors_->setCheckable(true);
  rotors_->setToolTip(rotorsTip());
  connect(rotors_, &QAction::toggled, this, [this](bool on) {
    onSimulation([on](SimulationWorker& w) { w.setRotorInertia(on); });
    statusBar()->showMessage(on ? tr("Servo rotors in the joints") : tr("No servo rotors"));
  });
  bar->addSeparator();
  QAction* follow = bar->addAction(tr("Follow"));
  follow->setCheckable(true);
  follow->setChecked(true);
  QAction* reset_view = bar->addAction(tr("Reset view"));

  connect(follow, &QAction::toggled, this, [this](bool on) { view_->setFollowRobot(on); });
  connect(reset_view, &QAction::triggered, view_, &RobotView::resetView);
  connect(voltage_, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
          [this] { editorChanged(); });
  // The worker exists after startSimulation(); connect through lambdas that look it up then.
  connect(play_, &QAction::toggled, this, [this](bool paused) {
    play_->setText(paused ? tr("Play") : tr("Pause"));
    onSimulation([paused](SimulationWorker& w) { w.setPaused(paused); });
  });
  connect(step, &QAction::triggered, this,
          [this] { onSimulation([](SimulationWorker& w) { w.stepOnce(); }); });
  connect(reset, &QAction::triggered, this,
          [this] { onSimulation([](SimulationWorker& w) { w.reset(); }); });
  connect(walk, &QAction::toggled, this, [this](bool on) {
    onSimulation([on](SimulationWorker& w) { w.setWalking(on); });
  });
  connect(speed, qOverload<int>(&QComboBox::activated), this, [this, speed](int index) {
    const double factor = speed->itemData(index).toDouble();
    onSimulation([factor](SimulationWorker& w) { w.setSpeedFactor(factor); });
  });
  connect(surface_, qOverload<int>(&QComboBox::activated), this, [this](int index) {
    if (const QString course = surface_->itemData(index).toString(); !course.isEmpty()) {
      onSimulation([course](SimulationWorker& w) { w.setCourse(course); });
      statusBar()->showMessage(tr("Course: %1").arg(course));
      return;
    }
    const Surface surface = surfacePresets()[static_cast<std::size_t>(index)];
    onSimulation([surface](SimulationWorker& w) { w.setSurface(surface); });
    statusBar()->showMessage(tr("Surface: %1").arg(QString::fromStdString(surface.name)));
  });
}

PhysicsEngine MainWindow::livePhysics() const {
  return physics_ != nullptr ? static_cast<PhysicsEngine>(physics_->currentData().toInt())
                             : PhysicsEngine::kBullet;
}

SimConfig MainWindow::liveConfig() const {
  SimConfig config;
  revision_.applyTo(config);
  config.physics = livePhysics();
  config.servo_rotor_inertia = rotors_ != nullptr && rotors_->isChecked();
  return config;
}

void MainWindow::setPhysics(PhysicsEngine engine) {
  const int index = physics_->findData(int(engine));
  if (index < 0) return;
  physics_->setCurrentIndex(index);
  onSimulation([engine](SimulationWorker& w) { w.setPhysics(engine); });
  statusBar()->showMessage(
      tr("Physics: %1").arg(QString::fromStdString(physicsEngineName(engine))));
}

void MainWindow::startSimulation() {
  const Candidate candidate =
      revision_.candidate(gait_panel_->gait(), morphology_panel_->morphology());
  worker_ = new SimulationWorker(*robot_, candidate, liveConfig());
  worker_->moveToThread(&simulation_thread_);
  connect(&simulation_thread_, &QThread::started, worker_, &SimulationWorker::start);
  connect(&simulation_thread_, &QThread::finished, worker_, &QObject::deleteLater);
  connect(worker_, &SimulationWorker::frame, this,
          [this](const SceneSnapshot& scene, const LiveReadout& readout) {
            if (showing_robot_)
              return;  // the robot run's view has the screen
            view_->showScene(scene, readout);
            morphology_panel_->setMeasured(readout.extensions, readout.time_s);
          });
  connect(worker_, &SimulationWorker::failed, this,
          [this](const QString& message) { statusBar()->showMessage(message); });
  simulation_thread_.start();
}

void MainWindow::editorChanged() {
  const GaitParams gait = gait_panel_->gait();
  const Morphology morphology = morphology_panel_->morphology();
  // Feasibility, shown in place: the sliders of what is wrong turn red. The revision's
  // controller rules and servos, as `dyret-cli gait show --robot` has them.
  const GaitPlanner planner(gait, morphology, revision_.candidate(gait, morphology).rules());
  const GaitAnalysis analysis =
      analyzeGait(planner, legGeometries(*robot_, morphology),
                  voltage_ ? voltage_->value() : kNominalSupplyV, 400, LegJointLimits{},
                  revision_.servos);
  feasibility_->showAnalysis(analysis);
  gait_panel_->markProblems(fieldsAtFault(gait, analysis), faultReasons(gait, analysis));
  // The control point nearest to the first unreachable foot target turns red.
  std::vector<int> bad_points;
  if (analysis.first_unreachable) {
    const auto& u = *analysis.first_unreachable;
    const double ground = planner.groundHeightMm(u.leg);
    const QPointF target(u.target_mm.y(), u.target_mm.z() - ground);
    const auto points = spline_->sidePoints();
    int nearest = 0;
    for (int i = 1; i < static_cast<int>(points.size()); ++i) {
      if (QLineF(points[i], target).length() < QLineF(points[nearest], target).length()) {
        nearest = i;
      }
    }
    bad_points.push_back(nearest);
  }
  spline_->markProblemPoints(bad_points);
  if (worker_) {
    const double voltage = voltage_ ? voltage_->value() : kNominalSupplyV;
    onSimulation([gait, morphology, voltage](SimulationWorker& w) {
      w.setGait(gait);
      w.setMorphology(morphology);
      w.setVoltage(voltage);
    });
  }
}

void MainWindow::updateRecentRuns() {
  recent_menu_->clear();
  const QStringList runs = QSettings().value("recent/runs").toStringList();
  for (const QString& run : runs) {
    connect(recent_menu_->addAction(run), &QAction::triggered, this, [this, run] { openRun(run); });
  }
  recent_menu_->setEnabled(!runs.isEmpty());
}

void MainWindow::rememberRun(const QString& path) {
  QSettings settings;
  QStringList runs = settings.value("recent/runs").toStringList();
  runs.removeAll(path);
  runs.prepend(path);
  settings.setValue("recent/runs", QStringList(runs.mid(0, 8)));
  updateRecentRuns();
}

void MainWindow::openCampaign(const QString& dir) {
  campaign_->openCampaign(dir);
  campaign_dock_->show();
  campaign_dock_->raise();
  statusBar()->showMessage(tr("Campaign %1").arg(dir));
}

void MainWindow::showTerrainDock() {
  // After the window's saved layout is restored and shown, or another tab stays in front.
  QTimer::singleShot(0, this, [this] {
    terrain_dock_->show();
    terrain_dock_->raise();
  });
}

bool MainWindow::openBaseline(const QString& path) {
  showTerrainDock();
  return terrain_->openBaseline(path);
}

void MainWindow::startAdaptation(const QString& course) {
  showTerrainDock();
  terrain_->startAdaptation(course, AdaptationPolicy::kAdaptive, 1);
}

void MainWindow::walkCourse(const QString& course) {
  const int index = surface_->findData(course);
  if (index >= 0) {
    surface_->setCurrentIndex(index);
  }
  onSimulation([course](SimulationWorker& w) { w.setCourse(course); });
  statusBar()->showMessage(tr("Course: %1").arg(course));
}

void MainWindow::openRun(const QString& path) {
  rememberRun(path);
  if (evolution_ != nullptr) {
    evolution_->openRun(path);
    statusBar()->showMessage(tr("Run %1").arg(path));
  }
}

void MainWindow::showGait(const GaitParams& gait) {
  shown_gait_ = gait;
  gait_panel_->setGait(gait);
  spline_->setGait(gait);
}

void MainWindow::loadCandidate(const GaitParams& gait, const Morphology& morphology) {
  showGait(gait);
  undo_->clear();
  shown_morphology_ = morphology;
  morphology_panel_->setMorphology(morphology);
  onSimulation([gait, morphology](SimulationWorker& w) { w.load(gait, morphology); });
  editorChanged();
}

bool MainWindow::openGaitFile(const QString& path) {
  if (!robot_) {
    return false;
  }
  try {
    const GaitFile file = loadGaitFile(path.toStdString(), MorphologyLimits::fromModel(*robot_));
    // The robot the file names (else the one shown) walks it.
    if (file.robot && *file.robot != revision_.name) {
      setRobotRevision(resolveRobotRevision(*file.robot, path.toStdString() + ": robot"));
    }
    loadCandidate(file.gait, gaitMorphologyOn(revision_, file, path.toStdString()));
    loaded_file_ = file;  // exported unedited, it keeps its provenance
    statusBar()->showMessage(tr("Loaded %1").arg(path));
    return true;
  } catch (const Error& e) {
    statusBar()->showMessage(QString::fromStdString(e.what()));
    return false;
  }
}

bool MainWindow::showsLoadedFileUnedited() const {
  // An individual of a run (or a file) as loaded: exported with its provenance.
  return loaded_file_ && loaded_file_->gait == gait_panel_->gait() &&
         loaded_file_->morphology == morphology_panel_->morphology();
}

void MainWindow::saveGait() {
  const bool unedited = showsLoadedFileUnedited();
  const QString suggested =
      unedited && loaded_file_->provenance && loaded_file_->provenance->individual
          ? QString::fromStdString(exportFileName(loaded_file_->provenance->run,
                                                  *loaded_file_->provenance->individual))
          : QString("gait.yaml");
  const QString path = QFileDialog::getSaveFileName(
      this, tr("Export gait"), suggested,
      tr("Gait file (*.yaml);;JSON (*.json);;DyRET ROS (*.ros.yaml)"));
  if (!path.isEmpty()) {
    exportGait(path);
  }
}

bool MainWindow::exportGait(const QString& path) {
  GaitFile file;
  if (showsLoadedFileUnedited()) {
    file = *loaded_file_;
  } else {
    file.robot = revision_.name;
    file.gait = gait_panel_->gait();
    file.morphology = morphology_panel_->morphology();
    file.provenance = Provenance{"", std::nullopt, std::nullopt, {}, "", "dyret-workbench editor"};
    if (loaded_file_ && loaded_file_->provenance && loaded_file_->provenance->individual) {
      // Edited from an individual: say which, without claiming its objectives.
      file.provenance->tool = "dyret-workbench editor, edited from individual " +
                              std::to_string(*loaded_file_->provenance->individual) + " of " +
                              loaded_file_->provenance->run;
    }
  }
  const GaitFormat format = path.endsWith(".ros.yaml") ? GaitFormat::kDyretRos
                            : path.endsWith(".json")   ? GaitFormat::kJson
                                                       : GaitFormat::kYaml;
  try {
    saveGaitFile(file, path.toStdString(), format);
    statusBar()->showMessage(tr("Exported %1").arg(path));
    return true;
  } catch (const Error& e) {
    statusBar()->showMessage(QString::fromStdString(e.what()));
    return false;
  }
}

}  // namespace dyret
