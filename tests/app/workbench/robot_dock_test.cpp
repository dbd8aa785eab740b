// The supervisor panel driving a real supervised run against the emulated robot (in-process, over
// pseudo-terminals): the operator's Ready key starts each walk, readings reach the panel, the run
// file is complete; Escape is an emergency stop.
#include "app/workbench/robot_dock.h"

#include <QDir>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QtTest>

#include "app/workbench/panel_operator.h"
#include "engine/model/urdf_loader.h"
#include "engine/store/run_store.h"
#include "tests/support/emulator_thread.h"
#include "widgets/supervisor_panel.h"

namespace {

using dyret::test::EmulatorThread;

const char* kTinyConfig =
    "format: dyret-experiment/1\nprotocol: p4\npopulation: 2\ngenerations: 1\nseed: 4\n";

}  // namespace

class RobotDockTest : public QObject {
  Q_OBJECT

 private slots:
  void theOperatorsReadyKeyDrivesASupervisedRun() {
    const dyret::RobotModel model =
        dyret::loadRobotModel(DYRET_RESOURCE_DIR_FOR_TESTS "/robots/dyret/dyret.urdf");
    EmulatorThread emulator(model);
    const QString dir = QDir::tempPath() + "/dyret-test-robot-dock";
    QDir(dir).removeRecursively();
    QDir().mkpath(dir);
    dyret::RobotDock dock;
    dock.setPorts(emulator.ports(), true);
    dock.resize(1100, 700);
    dock.show();
    dock.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&dock));  // the shortcuts are the window's
    QSignalSpy scenes(&dock, &dyret::RobotDock::robotScene);
    dock.startRun(kTinyConfig, "tiny.yaml", dir + "/run.db");
    int readies = 0;
    QElapsedTimer clock;
    clock.start();
    while (dock.running() && clock.elapsed() < 90000) {
      if (dock.panel()->question() == dyret::SupervisorPanel::kReady) {
        QVERIFY(dock.panel()->button("Ready")->isEnabled());
        if (readies == 0) {
          // A note while the robot waits: typing does not press the buttons.
          dock.panel()->noteField()->setFocus();
          QTest::keyClicks(dock.panel()->noteField(), "slipped on the tape");
          QTest::keyClick(dock.panel()->noteField(), Qt::Key_Return);
          QCOMPARE(dock.panel()->question(), dyret::SupervisorPanel::kReady);
          QVERIFY(dock.panel()->noteConfirmation().contains("slipped on the tape"));
          QTest::mouseClick(dock.panel()->noteButton(), Qt::LeftButton);
          dock.panel()->button("Ready")->setFocus();
        }
        QTest::keyClick(&dock, Qt::Key_Return);
        ++readies;
      } else if (dock.panel()->question() == dyret::SupervisorPanel::kFall) {
        QTest::keyClick(&dock, Qt::Key_S);  // a gait that falls: score it so
      } else if (dock.panel()->question() == dyret::SupervisorPanel::kProblem) {
        QTest::keyClick(&dock, Qt::Key_U);
      }
      QTest::qWait(20);
    }
    QVERIFY2(!dock.running(), qPrintable(dock.panel()->stepText()));
    QVERIFY(readies >= 2);
    QVERIFY(dock.panel()->readingsShown() > 0);
    // A pose stream is configured: the distance is measured, nobody types it.
    QVERIFY(!dock.panel()->distanceRow()->isVisible());
    // The event log has what the run file records (attempts, scores, the note).
    QVERIFY(dock.panel()->eventCount() >= 3);
    // The draw timer drew the measured robot (forward kinematics, on the GUI thread).
    QVERIFY(scenes.count() > 0);
    const auto scene = scenes.last().at(0).value<dyret::SceneSnapshot>();
    QVERIFY(scene.shapes.size() > 20);
    const auto store =
        dyret::RunStore::open((dir + "/run.db").toStdString(), dyret::RunAccess::kRead);
    int told = 0;
    for (const auto& e : store->evaluations())
      told += e.disposition == dyret::Disposition::kTold ? 1 : 0;
    QCOMPARE(told, 2);
    bool noted = false;
    for (const auto& e : store->events()) {
      noted =
          noted || (e.kind == "note" && e.message == "slipped on the tape" && e.individual_id > 0);
    }
    QVERIFY(noted);
  }

  void escapeIsAnEmergencyStop() {
    const dyret::RobotModel model =
        dyret::loadRobotModel(DYRET_RESOURCE_DIR_FOR_TESTS "/robots/dyret/dyret.urdf");
    EmulatorThread emulator(model);
    const QString dir = QDir::tempPath() + "/dyret-test-robot-dock-estop";
    QDir(dir).removeRecursively();
    QDir().mkpath(dir);
    dyret::RobotDock dock;
    dock.setPorts(emulator.ports(), true);
    dock.show();
    dock.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&dock));  // the shortcuts are the window's
    dock.startRun(kTinyConfig, "tiny.yaml", dir + "/run.db");
    QTRY_VERIFY_WITH_TIMEOUT(dock.panel()->question() == dyret::SupervisorPanel::kReady, 30000);
    QTest::keyClick(&dock, Qt::Key_Return);
    QTRY_VERIFY_WITH_TIMEOUT(dock.panel()->stepText() == "walk", 10000);
    QSignalSpy scenes(&dock, &dyret::RobotDock::robotScene);
    QSignalSpy finished(&dock, &dyret::RobotDock::runFinished);
    QTRY_VERIFY_WITH_TIMEOUT(scenes.count() > 0, 10000);
    QTest::keyClick(&dock, Qt::Key_Escape);
    QTRY_VERIFY_WITH_TIMEOUT(!dock.running(), 10000);
    // The stop stays on screen, the 3D view stays on the measured robot, frozen and marked...
    QVERIFY(dock.panel()->stepText().startsWith("EMERGENCY STOPPED: torque off"));
    QCOMPARE(finished.count(), 0);
    const auto last = scenes.last().at(1).value<dyret::LiveReadout>();
    QVERIFY(QString::fromStdString(last.status).startsWith("EMERGENCY STOPPED"));
    QVERIFY(last.alarm);
    const int frames = scenes.count();
    QTest::qWait(400);  // the draw timer ran four times: nothing new is drawn
    QCOMPARE(scenes.count(), frames);
    QVERIFY(!dock.findChild<QPushButton*>("new_robot_run")->isEnabled());
    QVERIFY(!dock.findChild<QPushButton*>("resume_robot_run")->isEnabled());
    // ...until the operator acknowledges.
    QTest::mouseClick(dock.panel()->button("Acknowledge"), Qt::LeftButton);
    QCOMPARE(finished.count(), 1);
    QVERIFY(!dock.panel()->stepText().contains("EMERGENCY"));
    QVERIFY(dock.findChild<QPushButton*>("new_robot_run")->isEnabled());
    const auto store =
        dyret::RunStore::open((dir + "/run.db").toStdString(), dyret::RunAccess::kRead);
    bool stopped = false;
    for (const auto& e : store->events())
      stopped = stopped || e.kind == "emergency_stop";
    QVERIFY(stopped);
    QVERIFY(store->evaluations().size() < 2);  // the one in flight is evaluated again on resume
  }

  void aLostLinkAndAnOverheatedServoShowWhatAndWhy() {
    const dyret::RobotModel model =
        dyret::loadRobotModel(DYRET_RESOURCE_DIR_FOR_TESTS "/robots/dyret/dyret.urdf");
    using Fault = dyret::hw::EmulatorFault;
    std::vector<Fault> faults(2);
    faults[0].kind = Fault::Kind::kLinkDrop;
    faults[0].at_evaluation = 1;
    faults[0].seconds = 1.5;
    faults[1].kind = Fault::Kind::kOverheat;
    faults[1].at_evaluation = 2;
    faults[1].servo = 4;
    faults[1].temperature_c = 75.0;
    EmulatorThread emulator(model, faults);
    const QString dir = QDir::tempPath() + "/dyret-test-robot-dock-faults";
    QDir(dir).removeRecursively();
    QDir().mkpath(dir);
    dyret::RobotDock dock;
    dock.setPorts(emulator.ports(), true);
    dock.show();
    // Whatever the panel shows while the run steps through the faults (the panel's slot ran
    // first: it was connected first).
    QStringList links;
    QStringList cooldowns;
    connect(dock.panelOperator(), &dyret::PanelOperator::stepChanged, this, [&] {
      if (!dock.panel()->cooldownText().isEmpty())
        cooldowns << dock.panel()->cooldownText();
    });
    connect(dock.panelOperator(), &dyret::PanelOperator::asked, this,
            [&] { links << dock.panel()->linkText(); });
    dock.startRun(kTinyConfig, "tiny.yaml", dir + "/run.db");
    QElapsedTimer clock;
    clock.start();
    while (dock.running() && clock.elapsed() < 90000) {
      const auto q = dock.panel()->question();
      if (q == dyret::SupervisorPanel::kReady)
        QTest::mouseClick(dock.panel()->button("Ready"), Qt::LeftButton);
      else if (q == dyret::SupervisorPanel::kFall)
        QTest::mouseClick(dock.panel()->button("Score as fallen"), Qt::LeftButton);
      else if (q == dyret::SupervisorPanel::kProblem)
        QTest::mouseClick(dock.panel()->button("Resume"), Qt::LeftButton);
      QTest::qWait(20);
    }
    QVERIFY(!dock.running());
    QVERIFY2(links.filter("LOST since").size() > 0, qPrintable(links.join(" | ")));
    QVERIFY2(cooldowns.filter("limit 70 C").size() > 0, qPrintable(cooldowns.join(" | ")));
    QVERIFY(cooldowns.filter("until 50 C").size() > 0);
    QVERIFY(dock.panel()->linkText().contains("answering"));  // readings came again
    QVERIFY(dock.panel()->eventCount() > 0);
  }

  void aPortThatDoesNotOpenIsSaidInThePanelAndADialog() {
    dyret::RobotDock dock;
    dyret::hw::HardwarePorts ports;
    ports.servo = "/nonexistent/servo-bus";
    ports.board = "/nonexistent/board";
    ports.imu = "/nonexistent/imu";
    dock.setPorts(ports, false);
    dock.show();
    const QString dir = QDir::tempPath() + "/dyret-test-robot-dock-badport";
    QDir(dir).removeRecursively();
    QDir().mkpath(dir);
    dock.startRun(kTinyConfig, "tiny.yaml", dir + "/run.db");
    QTRY_VERIFY_WITH_TIMEOUT(!dock.running(), 10000);
    QVERIFY2(dock.panel()->failureText().contains("/nonexistent/servo-bus"),
             qPrintable(dock.panel()->failureText()));
    QTRY_VERIFY_WITH_TIMEOUT(dock.findChild<QMessageBox*>("robot_run_failed") != nullptr, 5000);
    QVERIFY(dock.findChild<QMessageBox*>("robot_run_failed")->text().contains("/nonexistent"));
  }
};

QTEST_MAIN(RobotDockTest)
#include "robot_dock_test.moc"
