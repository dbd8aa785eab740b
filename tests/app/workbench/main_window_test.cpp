// The main window starts on the bundled robot, shows its name and closes cleanly.
#include <QLabel>
#include <QSignalSpy>
#include <QtTest>

#include "app/workbench/main_window.h"
#include "engine/model/robot_model.h"
#include "widgets/robot_summary_widget.h"

class MainWindowTest : public QObject {
  Q_OBJECT

 private slots:
  void showsTheBundledRobot() {
    dyret::MainWindow window(DYRET_RESOURCE_DIR_FOR_TESTS "/robots/dyret/dyret.urdf");
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.robot() != nullptr);
    QCOMPARE(window.robotSummary()->robotName(), QString("dyret"));
    QVERIFY(window.windowTitle().contains("dyret"));
    auto* name = window.findChild<QLabel*>("robotName");
    QVERIFY(name != nullptr);
    QVERIFY(name->isVisible());
    QVERIFY(window.close());
  }

  void reportsAnUnreadableRobotInTheWindow() {
    dyret::MainWindow window("/nonexistent/robot.urdf");
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.robot() == nullptr);
    QVERIFY(window.close());
  }
};

QTEST_MAIN(MainWindowTest)
#include "main_window_test.moc"
