// The supervisor panel driving a real supervised run against the emulated robot (in-process, over
// pseudo-terminals): the operator's Ready key starts each walk, readings reach the panel, the run
// file is complete; Escape is an emergency stop.
#include "app/workbench/robot_dock.h"

#include <QDir>
#include <QLineEdit>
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
    // The draw timer drew the measured robot (forward kinematics, on the GUI thread).
    QVERIFY(scenes.count() > 0);
    const auto scene = scenes.last().at(0).value<dyret::SceneSnapshot>();
    QVERIFY(scene.shapes.size() > 20);
    const auto store = dyret::RunStore::open((dir + "/run.db").toStdString(), dyret::RunAccess::kRead);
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
    QTest::keyClick(&dock, Qt::Key_Escape);
    QTRY_VERIFY_WITH_TIMEOUT(!dock.running(), 10000);
    const auto store = dyret::RunStore::open((dir + "/run.db").toStdString(), dyret::RunAccess::kRead);
    bool stopped = false;
    for (const auto& e : store->events())
      stopped = stopped || e.kind == "emergency_stop";
    QVERIFY(stopped);
    QVERIFY(store->evaluations().size() < 2);  // the one in flight is evaluated again on resume
  }
};

QTEST_MAIN(RobotDockTest)
#include "robot_dock_test.moc"
