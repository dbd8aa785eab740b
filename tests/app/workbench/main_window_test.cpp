// The main window on the bundled robot: it shows the robot's name, the live simulation draws
// into the 3D view, the editor steers it, and it closes cleanly.
#include <QAction>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QScrollArea>
#include <QSignalSpy>
#include <QSlider>
#include <QStatusBar>
#include <QtTest>

#include "app/workbench/main_window.h"
#include "engine/model/robot_model.h"
#include "widgets/gait_panel.h"
#include "widgets/morphology_panel.h"
#include "widgets/robot_summary_widget.h"
#include "widgets/robot_view.h"
#include "widgets/spline_editor.h"

#include <QApplication>
#include <QDir>
#include <QFile>

#include <QUndoStack>
#include "app/workbench/evolution_dock.h"
#include "app/workbench/panel_operator.h"
#include "app/workbench/robot_dock.h"
#include "engine/io/gait_file.h"
#include "engine/io/robot_revision_file.h"
#include "engine/model/urdf_loader.h"
#include "engine/store/run_report_builder.h"
#include "engine/store/run_session.h"
#include "tests/support/emulator_thread.h"
#include "widgets/pareto_plot.h"
#include "widgets/supervisor_panel.h"

class MainWindowTest : public QObject {
  Q_OBJECT

 private slots:
  void showsTheBundledRobotWalking() {
    dyret::MainWindow window(DYRET_RESOURCE_DIR_FOR_TESTS "/robots/dyret/dyret.urdf");
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.robot() != nullptr);
    QCOMPARE(window.robotSummary()->robotName(), QString("dyret"));
    QVERIFY(window.windowTitle().contains("dyret"));
    // Frames arrive from the simulation thread and are drawn.
    QTRY_VERIFY_WITH_TIMEOUT(window.robotView()->scene() != nullptr, 10000);
    QTRY_VERIFY_WITH_TIMEOUT(window.robotView()->framesDrawn() > 5, 10000);
    QTRY_VERIFY_WITH_TIMEOUT(window.robotView()->readout().time_s > 1.0, 10000);
    QVERIFY(!window.robotView()->scene()->shapes.empty());
    QVERIFY(window.close());
  }

  void morphologySliderChangesTheLegsInTheScene() {
    dyret::MainWindow window(DYRET_RESOURCE_DIR_FOR_TESTS "/robots/dyret/dyret.urdf");
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QTRY_VERIFY_WITH_TIMEOUT(window.robotView()->scene() != nullptr, 10000);
    window.morphologyPanel()->slider(0, 1)->setValue(950);  // tibia +95 mm on every leg
    // The actuators move at about 1 mm/s: after a few seconds the legs are measurably longer.
    QTRY_VERIFY_WITH_TIMEOUT(window.robotView()->readout().extensions[0].tibia_mm > 1.5, 15000);
    QVERIFY(window.robotView()->readout().extensions[3].tibia_mm > 1.0);
  }

  void aCourseChosenInTheToolbarIsWalkedAndDrawn() {
    dyret::MainWindow window(DYRET_RESOURCE_DIR_FOR_TESTS "/robots/dyret/dyret.urdf");
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QTRY_VERIFY_WITH_TIMEOUT(window.robotView()->scene() != nullptr, 10000);
    auto* surface = window.findChild<QComboBox*>("surface");
    const int mixed = surface->findData(QString("mixed"));
    QVERIFY(mixed >= 0);
    QVERIFY(surface->itemText(mixed).startsWith("course: "));
    surface->setCurrentIndex(mixed);
    emit surface->activated(mixed);
    // The next frames are of the course: its patches, the first strip's surface underfoot.
    QTRY_VERIFY_WITH_TIMEOUT(window.robotView()->scene()->ground_patches.size() == 3, 10000);
    QCOMPARE(window.robotView()->scene()->surface.name, std::string("concrete"));
    QCOMPARE(window.robotView()->scene()->ground_patches[2].surface.name, std::string("gravel"));
    QVERIFY(window.robotView()->scene()->ground_columns > 0);  // the sand's and gravel's bumps
    // Back to one surface.
    surface->setCurrentIndex(0);
    emit surface->activated(0);
    QTRY_VERIFY_WITH_TIMEOUT(window.robotView()->scene()->ground_patches.empty(), 10000);
    QVERIFY(window.close());
  }

  // The toolbar's Physics lists the engines of the build; a fresh robot walks in the one chosen.
  void theRobotWalksInThePhysicsEngineChosen() {
    dyret::MainWindow window(DYRET_RESOURCE_DIR_FOR_TESTS "/robots/dyret/dyret.urdf");
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QTRY_VERIFY_WITH_TIMEOUT(window.robotView()->scene() != nullptr, 10000);
    auto* physics = window.findChild<QComboBox*>("physics");
    QVERIFY(physics != nullptr);
    QCOMPARE(physics->currentText(), QString("bullet"));
    const int mujoco = physics->findText("mujoco");
    if (!dyret::physicsEngineBuilt(dyret::PhysicsEngine::kMujoco)) {
      QCOMPARE(mujoco, -1);
      QSKIP("no MuJoCo in this build");
    }
    QVERIFY(mujoco >= 0);
    QTRY_VERIFY_WITH_TIMEOUT(window.robotView()->scene()->time_s > 1.0, 10000);
    physics->setCurrentIndex(mujoco);
    emit physics->activated(mujoco);
    // A fresh robot (its clock starts again), and it walks forward.
    QTRY_VERIFY_WITH_TIMEOUT(window.robotView()->scene()->time_s < 1.0, 10000);
    const double start_y = window.robotView()->scene()->base_pose.translation().y();
    QTRY_VERIFY_WITH_TIMEOUT(
        window.robotView()->scene()->base_pose.translation().y() > start_y + 0.05, 20000);
    QVERIFY(window.statusBar()->currentMessage().contains("mujoco"));
    QVERIFY(window.close());
  }

  // The toolbar's Rotors puts the servos' rotor inertia in the live robot's joints: a fresh robot
  // that walks; a calibration that records the rotors decides them and locks the toggle.
  void theRotorsToggleRestartsTheRobotAndACalibrationDecidesIt() {
    dyret::MainWindow window(DYRET_RESOURCE_DIR_FOR_TESTS "/robots/dyret/dyret.urdf",
                             dyret::resolveRobotRevision("dyret-2018"));
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QTRY_VERIFY_WITH_TIMEOUT(window.robotView()->scene() != nullptr, 10000);
    auto* rotors = window.findChild<QAction*>("rotor_inertia");
    QVERIFY(rotors != nullptr);
    QVERIFY(rotors->isCheckable());
    QVERIFY(!rotors->isChecked());
    QVERIFY(rotors->isEnabled());
    QTRY_VERIFY_WITH_TIMEOUT(window.robotView()->scene()->time_s > 1.0, 10000);
    rotors->trigger();
    QVERIFY(rotors->isChecked());
    QVERIFY(window.statusBar()->currentMessage().contains("rotors"));
    QTRY_VERIFY_WITH_TIMEOUT(window.robotView()->scene()->time_s < 1.0, 10000);
    const double start_y = window.robotView()->scene()->base_pose.translation().y();
    QTRY_VERIFY_WITH_TIMEOUT(
        window.robotView()->scene()->base_pose.translation().y() > start_y + 0.05, 20000);

    dyret::Calibration without;
    without.robot = "dyret-2018";
    without.servo_rotor_inertia = false;
    window.setCalibration(without, "no-rotors.yaml");
    QVERIFY(!rotors->isChecked());
    QVERIFY(!rotors->isEnabled());
    QVERIFY(rotors->toolTip().contains("calibration"));
    // A calibration silent on the rotors leaves them to the toggle again.
    dyret::Calibration silent;
    silent.robot = "dyret-2018";
    window.setCalibration(silent, "lab.yaml");
    QVERIFY(rotors->isEnabled());
    QVERIFY(!rotors->isChecked());
    QVERIFY(window.close());
  }

  void gaitSliderReachesTheFeasibilityPanel() {
    dyret::MainWindow window(DYRET_RESOURCE_DIR_FOR_TESTS "/robots/dyret/dyret.urdf");
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QSlider* frequency = window.gaitPanel()->slider("frequency_hz");
    frequency->setValue(frequency->maximum());  // 2 Hz: beyond the servos and the speed cap
    QVERIFY(frequency->styleSheet().contains("#d03030"));
  }

  void draggingAControlPointChangesTheGaitAndUndoRestoresIt() {
    dyret::MainWindow window(DYRET_RESOURCE_DIR_FOR_TESTS "/robots/dyret/dyret.urdf");
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    dyret::SplineEditor* editor = window.splineEditor();
    const double height_before =
        std::get<dyret::HighLevelGait>(window.gaitPanel()->gait()).step_height_mm;
    // Drag the top point (P3) 30 px up.
    const QPoint from = editor->sideViewPosition(3).toPoint();
    QTest::mousePress(editor, Qt::LeftButton, Qt::NoModifier, from);
    QMouseEvent move(QEvent::MouseMove, from - QPoint(0, 30), Qt::LeftButton, Qt::LeftButton,
                     Qt::NoModifier);
    QApplication::sendEvent(editor, &move);
    QTest::mouseRelease(editor, Qt::LeftButton, Qt::NoModifier, from - QPoint(0, 30));
    const double height_after =
        std::get<dyret::HighLevelGait>(window.gaitPanel()->gait()).step_height_mm;
    QVERIFY2(height_after > height_before + 5,
             qPrintable(QString("%1 -> %2").arg(height_before).arg(height_after)));
    QCOMPARE(std::get<dyret::HighLevelGait>(editor->gait()).step_height_mm, height_after);
    QCOMPARE(window.undoStack()->count(), 1);
    window.undoStack()->undo();
    QCOMPARE(std::get<dyret::HighLevelGait>(window.gaitPanel()->gait()).step_height_mm,
             height_before);
    QCOMPARE(std::get<dyret::HighLevelGait>(editor->gait()).step_height_mm, height_before);
    window.undoStack()->redo();
    QCOMPARE(std::get<dyret::HighLevelGait>(window.gaitPanel()->gait()).step_height_mm,
             height_after);
  }

  // A tiny evolution from the window: the plot, the 3D view and the store agree, and clicking a
  // point of the front loads that individual into the editor.
  void tinyEvolutionAndClickingAPointLoadsTheIndividual() {
    const QString dir = QDir::tempPath() + "/dyret-test-gui-evolution";
    QDir(dir).removeRecursively();
    QDir().mkpath(dir);
    QFile config(dir + "/tiny.yaml");
    QVERIFY(config.open(QIODevice::WriteOnly));
    config.write(
        "format: dyret-experiment/1\nproblem: dyret\nprotocol: p4\npopulation: 4\ngenerations: "
        "2\nseed: 5\nthreads: 1\n");
    config.close();
    dyret::MainWindow window(DYRET_RESOURCE_DIR_FOR_TESTS "/robots/dyret/dyret.urdf");
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    dyret::EvolutionDock* evolution = window.evolutionDock();
    QVERIFY(evolution->plot()->showsEmptyHint());  // not bare axes: what to do
    evolution->startRun(config.fileName(), dir + "/tiny.db");
    QTRY_VERIFY_WITH_TIMEOUT(!evolution->running(), 60000);
    evolution->refresh();
    const auto store =
        dyret::RunStore::open((dir + "/tiny.db").toStdString(), dyret::RunAccess::kRead);
    const dyret::RunReport report = dyret::buildRunReport(*store);
    QCOMPARE(report.evaluations.size(), std::size_t(8));
    // The file is read on the reader thread; the plot follows.
    QTRY_COMPARE_WITH_TIMEOUT(evolution->plot()->pointCount(), report.evaluations.size(), 10000);

    QSignalSpy selected(evolution->plot(), &dyret::ParetoPlot::individualSelected);
    const std::int64_t id = report.front.front().id;
    const auto position = evolution->plot()->canvasPosition(id);
    QVERIFY(position.has_value());
    QTest::mouseClick(evolution->plot()->canvas(), Qt::LeftButton, Qt::NoModifier, *position);
    QCOMPARE(selected.count(), 1);
    // The editor shows the decoded individual; the 3D view plays it.
    const dyret::ExperimentConfig run_config = dyret::runConfig(*store);
    const dyret::Candidate expected =
        run_config.genome.decode(store->individual(selected.at(0).at(0).toLongLong())->genes);
    QVERIFY(window.gaitPanel()->gait() == expected.gait);
    QVERIFY(window.morphologyPanel()->morphology() == expected.morphology);
    QTRY_VERIFY_WITH_TIMEOUT(window.robotView()->readout().time_s > 0.5, 10000);
    // Readable plots: units on the axes, generations counted from 1, genes in their units, the
    // clicked individual highlighted, a finished run's bar full, the run in Recent runs.
    QVERIFY(!evolution->plot()->showsEmptyHint());
    QCOMPARE(evolution->plot()->axisTitle(true), QString("speed (m/min)"));
    QVERIFY(evolution->plot()->axisTitle(false).startsWith("stability"));
    QCOMPARE(evolution->plot()->populationTitle(), QString("population, generation 2"));
    QCOMPARE(evolution->plot()->selected(), std::optional<std::int64_t>(id));
    QCOMPARE(evolution->progressBar()->value(), evolution->progressBar()->maximum());
    QVERIFY(QSettings().value("recent/runs").toStringList().contains(dir + "/tiny.db"));
    // Exported from the window, the individual keeps its provenance, as `dyret-cli export`.
    QVERIFY(window.exportGait(dir + "/exported.yaml"));
    const dyret::GaitFile exported = dyret::loadGaitFile((dir + "/exported.yaml").toStdString());
    QVERIFY(exported.provenance.has_value());
    QCOMPARE(exported.provenance->individual, std::optional<std::int64_t>(id));
    QCOMPARE(QString::fromStdString(exported.provenance->run), dir + "/tiny.db");
    QVERIFY(exported.provenance->generation.has_value());
    QCOMPARE(exported.provenance->objectives.size(), std::size_t(2));
    QVERIFY(!exported.provenance->date.empty());
    QVERIFY(exported.gait == expected.gait);
  }

  // A supervised run on the (emulated) robot from the window: the 3D view shows the robot as
  // measured, the leg sliders follow the measured lengths, the evolution dock shows the run.
  void aRobotRunShowsTheMeasuredRobot() {
    const dyret::RobotModel model =
        dyret::loadRobotModel(DYRET_RESOURCE_DIR_FOR_TESTS "/robots/dyret/dyret.urdf");
    dyret::test::EmulatorThread emulator(model);
    const QString dir = QDir::tempPath() + "/dyret-test-gui-robot-run";
    QDir(dir).removeRecursively();
    QDir().mkpath(dir);
    dyret::MainWindow window(DYRET_RESOURCE_DIR_FOR_TESTS "/robots/dyret/dyret.urdf");
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    dyret::RobotDock* dock = window.robotDock();
    dock->setPorts(emulator.ports(), true);
    dock->startRun(
        "format: dyret-experiment/1\nprotocol: p4\npopulation: 2\ngenerations: 1\nseed: 4\n"
        "morphology_genes: all\n",
        "tiny.yaml", dir + "/robot.db");
    bool saw_lengths = false;
    bool saw_new_run_disabled = false;
    QElapsedTimer clock;
    clock.start();
    while (dock->running() && clock.elapsed() < 60000) {
      const dyret::PanelOperator::Question q = dock->panelOperator()->pending();
      if (q == dyret::PanelOperator::Question::kReady) {
        // Standing at the start line: the sliders show the legs' measured lengths.
        const double femur = window.morphologyPanel()->morphology().legs()[0].femur_mm;
        saw_lengths = saw_lengths || femur > 0.5;
        // One writer: no evolution run may start while the robot run writes its file.
        saw_new_run_disabled =
            saw_new_run_disabled ||
            !window.evolutionDock()->findChild<QPushButton*>("new_run")->isEnabled();
        dock->panelOperator()->answer({dyret::hw::OperatorAnswer::Kind::kReady});
      } else if (q == dyret::PanelOperator::Question::kFall) {
        dock->panelOperator()->answer({dyret::hw::OperatorAnswer::Kind::kScoreAsFallen});
      } else if (q == dyret::PanelOperator::Question::kProblem) {
        dock->panelOperator()->answer({dyret::hw::OperatorAnswer::Kind::kResume});
      }
      QTest::qWait(20);
    }
    QVERIFY(!dock->running());
    QVERIFY(saw_lengths);
    QVERIFY(saw_new_run_disabled);
    QVERIFY(window.evolutionDock()->findChild<QPushButton*>("new_run")->isEnabled());
    QTRY_COMPARE_WITH_TIMEOUT(window.evolutionDock()->runPath(), dir + "/robot.db", 5000);
    QTRY_COMPARE_WITH_TIMEOUT(window.evolutionDock()->plot()->pointCount(), std::size_t(2), 10000);
  }

  // The E-STOP is in sight at every window size down to 1024 x 700, outside any scroll area, and
  // a robot run raises the supervisor's dock.
  void theEmergencyStopIsInSightAtEverySize() {
    dyret::MainWindow window(DYRET_RESOURCE_DIR_FOR_TESTS "/robots/dyret/dyret.urdf");
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    window.findChild<QDockWidget*>("Robot supervisor")->raise();
    dyret::SupervisorPanel* panel = window.robotDock()->panel();
    QPushButton* estop = panel->emergencyStopButton();
    for (const QSize size : {QSize(1600, 1000), QSize(1280, 800), QSize(1024, 700)}) {
      window.resize(size);
      QTest::qWait(100);
      for (int state = 0; state < 3; ++state) {
        if (state == 1) {
          panel->setRunning(true);
          panel->ask(dyret::SupervisorPanel::kReady, "individual 1");
        } else if (state == 2) {
          panel->setEmergencyStopped();
        }
        QApplication::processEvents();
        const QRect in_window(estop->mapTo(&window, QPoint(0, 0)), estop->size());
        QVERIFY2(estop->isVisible(),
                 qPrintable(QString("%1x%2").arg(size.width()).arg(size.height())));
        QVERIFY2(window.rect().contains(in_window),
                 qPrintable(QString("%1x%2 state %3: E-STOP at %4,%5 %6x%7")
                                .arg(size.width())
                                .arg(size.height())
                                .arg(state)
                                .arg(in_window.x())
                                .arg(in_window.y())
                                .arg(in_window.width())
                                .arg(in_window.height())));
        for (QWidget* p = estop->parentWidget(); p != nullptr; p = p->parentWidget())
          QVERIFY(qobject_cast<QScrollArea*>(p) == nullptr);
      }
      panel->setRunning(false);
    }
  }

  // One Ctrl+Z undoes one control's edits; leg-length edits are on the same stack.
  void undoStepsAreOneControlEachAndIncludeTheLegs() {
    dyret::MainWindow window(DYRET_RESOURCE_DIR_FOR_TESTS "/robots/dyret/dyret.urdf");
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    const auto gait = [&] { return std::get<dyret::HighLevelGait>(window.gaitPanel()->gait()); };
    const dyret::HighLevelGait before = gait();
    window.gaitPanel()->slider("step_height_mm")->setValue(500);
    window.gaitPanel()->slider("step_height_mm")->setValue(600);  // the same control: merged
    window.gaitPanel()->slider("wag_amplitude_x_mm")->setValue(300);
    QCOMPARE(window.undoStack()->count(), 2);
    window.morphologyPanel()->slider(0, 0)->setValue(150);
    window.morphologyPanel()->slider(0, 0)->setValue(200);
    window.morphologyPanel()->slider(0, 1)->setValue(300);
    QCOMPARE(window.undoStack()->count(), 4);
    QVERIFY(window.undoStack()->canUndo());
    window.undoStack()->undo();  // the tibia
    QCOMPARE(window.morphologyPanel()->morphology().legs()[0].tibia_mm, 0.0);
    QCOMPARE(window.morphologyPanel()->morphology().legs()[0].femur_mm, 20.0);
    window.undoStack()->undo();  // the femur
    QCOMPARE(window.morphologyPanel()->morphology().legs()[0].femur_mm, 0.0);
    window.undoStack()->undo();  // the wag amplitude only
    QCOMPARE(gait().wag_amplitude_x_mm, before.wag_amplitude_x_mm);
    QVERIFY(gait().step_height_mm != before.step_height_mm);
    window.undoStack()->undo();  // the step height
    QCOMPARE(gait().step_height_mm, before.step_height_mm);
    window.undoStack()->redo();
    QCOMPARE(gait().step_height_mm, 60.0);
    QCOMPARE(gait().wag_amplitude_x_mm, before.wag_amplitude_x_mm);
  }

  // A typed value is taken when Enter is pressed; out of range it is clamped, with a note.
  void typedValuesAreTakenOnEnter() {
    dyret::MainWindow window(DYRET_RESOURCE_DIR_FOR_TESTS "/robots/dyret/dyret.urdf");
    window.show();
    window.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&window));
    QDoubleSpinBox* frequency = window.gaitPanel()->spinBox("frequency_hz");
    frequency->setFocus();
    frequency->selectAll();
    QTest::keyClicks(frequency, "1.2");
    QTest::keyClick(frequency, Qt::Key_Return);
    QCOMPARE(std::get<dyret::HighLevelGait>(window.gaitPanel()->gait()).frequency_hz, 1.2);
    QVERIFY(window.gaitPanel()->noteText().isEmpty());
    frequency->selectAll();
    QTest::keyClicks(frequency, "5");
    QTest::keyClick(frequency, Qt::Key_Return);
    QCOMPARE(std::get<dyret::HighLevelGait>(window.gaitPanel()->gait()).frequency_hz, 2.0);
    QVERIFY2(window.gaitPanel()->noteText().contains("out of range"),
             qPrintable(window.gaitPanel()->noteText()));
  }

  // A red mark says which check failed, with its numbers; every slider says what it is.
  void aRedMarkSaysWhichCheckFailed() {
    dyret::MainWindow window(DYRET_RESOURCE_DIR_FOR_TESTS "/robots/dyret/dyret.urdf");
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QSlider* step = window.gaitPanel()->slider("step_length_mm");
    QVERIFY(step->toolTip().contains("Range 0 to 300 mm"));
    QSlider* frequency = window.gaitPanel()->slider("frequency_hz");
    frequency->setValue(frequency->maximum());
    QVERIFY(frequency->styleSheet().contains("#d03030"));
    QVERIFY2(frequency->toolTip().contains("rpm servo limit at 14.8 V"),
             qPrintable(frequency->toolTip()));
    QVERIFY(frequency->toolTip().contains("lower step length or frequency"));
    QVERIFY(step->toolTip().contains("m/min cap"));
  }

  void theViewMenuListsEveryDockAndResetsTheLayout() {
    dyret::MainWindow window(DYRET_RESOURCE_DIR_FOR_TESTS "/robots/dyret/dyret.urdf");
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QMenu* view = nullptr;
    for (QAction* a : window.menuBar()->actions()) {
      if (a->text() == "&View")
        view = a->menu();
    }
    QVERIFY(view != nullptr);
    QStringList items;
    for (QAction* a : view->actions())
      items << a->text();
    for (QDockWidget* d : window.findChildren<QDockWidget*>())
      QVERIFY2(items.contains(d->windowTitle()), qPrintable(d->windowTitle()));
    QVERIFY(items.contains("&Reset layout"));
    QDockWidget* gait = window.findChild<QDockWidget*>("Gait");
    gait->setFloating(true);  // dragged out by accident
    window.findChild<QDockWidget*>("Feasibility")->hide();
    window.resetLayout();
    QVERIFY(!gait->isFloating());
    QVERIFY(!window.findChild<QDockWidget*>("Feasibility")->isHidden());
  }

  void f1ListsTheKeyboardShortcuts() {
    dyret::MainWindow window(DYRET_RESOURCE_DIR_FOR_TESTS "/robots/dyret/dyret.urdf");
    window.show();
    window.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&window));
    QTest::keyClick(&window, Qt::Key_F1);
    QTRY_VERIFY_WITH_TIMEOUT(window.findChild<QMessageBox*>("shortcuts") != nullptr, 5000);
    const QString text = window.findChild<QMessageBox*>("shortcuts")->text();
    for (const char* key : {"Esc", "Space", "Ctrl+R", "Ctrl+Z", "F1", "Return"})
      QVERIFY2(text.contains(key), key);
  }

  // The robot revision is shown and chosen in the window: its servos in the feasibility panel,
  // its leg ranges on the sliders; a gait file that names its robot switches to it.
  void theRobotRevisionIsShownAndFollowsTheGaitFile() {
    const dyret::RobotRevision r2019 = dyret::resolveRobotRevision("dyret-2019");
    dyret::MainWindow window(DYRET_RESOURCE_DIR_FOR_TESTS "/robots/dyret/dyret.urdf", r2019);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.windowTitle().contains("dyret-2019"));
    auto* choice = window.findChild<QComboBox*>("robot_revision");
    QVERIFY(choice != nullptr);
    QCOMPARE(choice->currentText(), QString("dyret-2019"));
    QCOMPARE(window.morphologyPanel()->slider(0, 0)->maximum(), 500);  // femur 0-50 mm
    const auto servo_text = [&] {
      QStringList texts;
      for (QLabel* l : window.findChildren<QLabel*>())
        texts << l->text();
      return texts.join("|");
    };
    QVERIFY(servo_text().contains("servo 55"));  // the MX-106 at femur and tibia
    window.morphologyPanel()->slider(0, 0)->setValue(450);
    QVERIFY(window.undoStack()->canUndo());
    // Switched by hand: the 45 mm femur comes inside dyret-2018's 0-25 mm, and the edit made on
    // dyret-2019 does not undo onto it.
    window.setRobotRevision(dyret::resolveRobotRevision("dyret-2018"));
    QCOMPARE(window.morphologyPanel()->morphology().legs()[0].femur_mm, 25.0);
    QVERIFY(!window.undoStack()->canUndo());
    window.setRobotRevision(r2019);
    QVERIFY(window.openGaitFile(DYRET_RESOURCE_DIR_FOR_TESTS "/gaits/p2-base.yaml"));
    QCOMPARE(window.robotRevision().name, std::string("dyret-2018"));
    QCOMPARE(choice->currentText(), QString("dyret-2018"));
    QVERIFY(window.windowTitle().contains("dyret-2018"));
    QCOMPARE(window.morphologyPanel()->slider(0, 0)->maximum(), 250);  // femur 0-25 mm
    QVERIFY(!servo_text().contains("servo 55"));  // MX-64AT everywhere: 78 rpm
    QVERIFY(servo_text().contains("servo 78"));
  }

  void aCalibrationIsShownAndTheRunsStartedHereKeepIt() {
    const QString dir = QDir::tempPath() + "/dyret-test-gui-calibration";
    QDir(dir).removeRecursively();
    QDir().mkpath(dir);
    const auto write = [&](const QString& name, const char* text) {
      QFile file(dir + "/" + name);
      QVERIFY(file.open(QIODevice::WriteOnly));
      file.write(text);
    };
    write("tiny-2018.yaml",
          "format: dyret-experiment/1\nproblem: dyret\nrobot: dyret-2018\nprotocol: p4\n"
          "population: 4\ngenerations: 1\nseed: 5\nthreads: 1\n");
    write("tiny-2019.yaml",
          "format: dyret-experiment/1\nproblem: dyret\nrobot: dyret-2019\nprotocol: p4\n"
          "population: 4\ngenerations: 1\nseed: 5\nthreads: 1\n");
    dyret::Calibration calibration;
    calibration.robot = "dyret-2018";
    calibration.surfaces["lab-carpet"].friction = 0.5;
    calibration.servo_backlash_rad = 0.003;
    dyret::MainWindow window(DYRET_RESOURCE_DIR_FOR_TESTS "/robots/dyret/dyret.urdf",
                             dyret::resolveRobotRevision("dyret-2018"));
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    window.setCalibration(calibration, "lab.yaml");
    QVERIFY2(window.windowTitle().contains("calibrated: lab.yaml"), qPrintable(window.windowTitle()));
    // The live robot walks on, calibrated.
    QTRY_VERIFY_WITH_TIMEOUT(window.robotView()->readout().time_s > 0.5, 10000);

    dyret::EvolutionDock* evolution = window.evolutionDock();
    evolution->startRun(dir + "/tiny-2018.yaml", dir + "/calibrated.db");
    QTRY_VERIFY_WITH_TIMEOUT(!evolution->running(), 60000);
    {
      const auto store =
          dyret::RunStore::open((dir + "/calibrated.db").toStdString(), dyret::RunAccess::kRead);
      const auto kept = dyret::runConfig(*store).calibration;
      QVERIFY(kept.has_value());
      QVERIFY(*kept == calibration);
    }

    // On another robot the calibration is not used, and a run for that robot is refused.
    window.setRobotRevision(dyret::resolveRobotRevision("dyret-2019"));
    QVERIFY2(window.windowTitle().contains("calibration for dyret-2018 not used"),
             qPrintable(window.windowTitle()));
    QSignalSpy messages(evolution, &dyret::EvolutionDock::message);
    evolution->startRun(dir + "/tiny-2019.yaml", dir + "/refused.db");
    QTRY_VERIFY_WITH_TIMEOUT(!evolution->running(), 10000);
    QVERIFY(!QFile::exists(dir + "/refused.db"));
    bool said = false;
    for (const QList<QVariant>& m : messages) {
      said = said || m.at(0).toString().contains("fitted on dyret-2018, not on dyret-2019");
    }
    QVERIFY(said);
    // Without a calibration the title says nothing of one.
    window.setCalibration(std::nullopt);
    QVERIFY(!window.windowTitle().contains("calibrat"));
  }

  void reportsAnUnreadableRobotInTheWindow() {
    dyret::MainWindow window("/nonexistent/robot.urdf");
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.robot() == nullptr);
    QVERIFY(window.statusBar()->currentMessage().contains("/nonexistent/robot.urdf: no such file"));
    QVERIFY(window.close());
  }
};

QTEST_MAIN(MainWindowTest)
#include "main_window_test.moc"
