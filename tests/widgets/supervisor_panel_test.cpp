// The operator's panel on its own: the E-STOP stays in one place outside any scroll area in every
// state, an emergency stop stays shown until acknowledged, a lost link and a cooldown say what and
// since when, notes attach with Return and are confirmed, and the event log fills.
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QSignalSpy>
#include <QtTest>

#include "widgets/supervisor_panel.h"

namespace {

bool insideAScrollArea(const QWidget* w) {
  for (const QWidget* p = w->parentWidget(); p != nullptr; p = p->parentWidget()) {
    if (qobject_cast<const QScrollArea*>(p) != nullptr)
      return true;
  }
  return false;
}

/// The E-STOP's rectangle in the panel's coordinates.
QRect estopRect(const dyret::SupervisorPanel& panel) {
  const QPushButton* b = panel.emergencyStopButton();
  return QRect(b->mapTo(&panel, QPoint(0, 0)), b->size());
}

}  // namespace

class SupervisorPanelTest : public QObject {
  Q_OBJECT

 private slots:
  void theEmergencyStopStaysInPlaceInEveryState() {
    for (const QSize size : {QSize(1024, 420), QSize(700, 300), QSize(1500, 600)}) {
      dyret::SupervisorPanel panel;
      panel.resize(size);
      panel.show();
      QVERIFY(QTest::qWaitForWindowExposed(&panel));
      QVERIFY(!insideAScrollArea(panel.emergencyStopButton()));
      const QRect idle = estopRect(panel);
      QVERIFY2(panel.rect().contains(idle),
               qPrintable(QString("%1x%2").arg(size.width()).arg(size.height())));
      std::vector<QRect> seen;
      panel.setRunning(true);
      panel.setStep("wait for ready", "Put the robot on the start line");
      panel.ask(dyret::SupervisorPanel::kReady, "individual 3, attempt 1");
      QApplication::processEvents();
      seen.push_back(estopRect(panel));
      panel.setStep("paused: problem", "link lost: servo bus /dev/ttyUSB0: no answer");
      panel.ask(dyret::SupervisorPanel::kProblem, "link lost: servo bus /dev/ttyUSB0: no answer");
      QApplication::processEvents();
      seen.push_back(estopRect(panel));
      panel.setStep("cooldown", "BL tibia at 75 C (limit 70 C); servos resting limp until 50 C");
      QApplication::processEvents();
      seen.push_back(estopRect(panel));
      panel.setStep("walk", QString(400, 'x'));  // a long instruction wraps, it does not push
      QApplication::processEvents();
      seen.push_back(estopRect(panel));
      panel.setEmergencyStopped();
      QApplication::processEvents();
      seen.push_back(estopRect(panel));
      for (const QRect& r : seen)
        QCOMPARE(r, idle);
      QVERIFY(panel.emergencyStopButton()->isVisible());
    }
  }

  void anEmergencyStopIsShownUntilAcknowledged() {
    dyret::SupervisorPanel panel;
    panel.show();
    QSignalSpy acknowledged(&panel, &dyret::SupervisorPanel::emergencyStopAcknowledged);
    panel.setRunning(true);
    panel.setStep("walk", "walking forward");
    panel.setEmergencyStopped();
    QVERIFY(panel.stepText().startsWith("EMERGENCY STOPPED: torque off"));
    // The run's last words do not replace it; the run ending does not either.
    panel.setStep("walk", "walking forward");
    panel.setRunning(false);
    QVERIFY(panel.stepText().startsWith("EMERGENCY STOPPED"));
    QVERIFY(!panel.button("Ready")->isEnabled());
    QPushButton* ack = panel.button("Acknowledge");
    QVERIFY(ack != nullptr && ack->isVisible());
    QTest::mouseClick(ack, Qt::LeftButton);
    QCOMPARE(acknowledged.count(), 1);
    QVERIFY(!panel.emergencyStopped());
    QVERIFY(!panel.stepText().contains("EMERGENCY"));
    QVERIFY(!ack->isVisible());
  }

  void aLostLinkSaysWhichAndSinceWhenUntilReadingsCome() {
    dyret::SupervisorPanel panel;
    panel.setRunning(true);
    panel.showReading({});
    QVERIFY(panel.linkText().contains("answering"));
    panel.ask(dyret::SupervisorPanel::kProblem, "link lost: servo bus /dev/ttyUSB0: no answer");
    QVERIFY(panel.linkText().contains("LOST since"));
    QVERIFY(panel.linkText().contains("servo bus /dev/ttyUSB0"));
    const QString first = panel.linkText();
    panel.showReading({});  // a reading while the problem is still asked does not clear it
    QCOMPARE(panel.linkText(), first);
    panel.ask(dyret::SupervisorPanel::kProblem, "the link is still down after 10 tries");
    QVERIFY(panel.linkText().contains(first.mid(first.indexOf("since"), 14)));  // same time
    QTest::mouseClick(panel.button("Resume"), Qt::LeftButton);
    panel.showReading({});
    QVERIFY(panel.linkText().contains("answering"));
  }

  void aCooldownShowsTheServoItsTemperatureAndTheTarget() {
    dyret::SupervisorPanel panel;
    panel.setRunning(true);
    QVERIFY(panel.cooldownText().isEmpty());
    panel.setStep("cooldown",
                  "BL tibia at 75 C (limit 70 C); servos resting limp until 50 C, "
                  "hottest now 61 C");
    QVERIFY(panel.cooldownText().contains("BL tibia at 75 C"));
    QVERIFY(panel.cooldownText().contains("limit 70 C"));
    QVERIFY(panel.cooldownText().contains("until 50 C"));
    panel.setStep("start pose", "");
    QVERIFY(panel.cooldownText().isEmpty());
  }

  void aNoteAttachesWithReturnAndIsConfirmed() {
    dyret::SupervisorPanel panel;
    panel.show();
    panel.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&panel));
    QSignalSpy notes(&panel, &dyret::SupervisorPanel::noteAdded);
    QSignalSpy answers(&panel, &dyret::SupervisorPanel::answered);
    panel.setRunning(true);
    panel.ask(dyret::SupervisorPanel::kReady, "");
    panel.noteField()->setFocus();
    QTest::keyClicks(panel.noteField(), "slipped on the tape");
    QTest::keyClick(panel.noteField(), Qt::Key_Return);
    QCOMPARE(notes.count(), 1);
    QCOMPARE(notes.at(0).at(0).toString(), QString("slipped on the tape"));
    QCOMPARE(answers.count(), 0);  // Return with a note is not Ready
    QVERIFY(panel.noteConfirmation().contains("slipped on the tape"));
    QVERIFY(panel.noteField()->text().isEmpty());
    QTest::keyClick(panel.noteField(), Qt::Key_Return);  // an empty note: Return is Ready
    QCOMPARE(answers.count(), 1);
    QCOMPARE(notes.count(), 1);
  }

  void theDistanceRowOnlyWithoutAPoseStream() {
    dyret::SupervisorPanel panel;
    panel.show();
    panel.setPoseStreamConfigured(true);
    QVERIFY(!panel.distanceRow()->isVisible());
    panel.setPoseStreamConfigured(false);
    QVERIFY(panel.distanceRow()->isVisible());
  }

  void failuresAndEventsShowInThePanel() {
    dyret::SupervisorPanel panel;
    panel.showFailure("/dev/nope: cannot open the servo bus port");
    QVERIFY(panel.failureText().contains("/dev/nope"));
    panel.setRunning(true);  // a new start clears the old failure
    QVERIFY(panel.failureText().isEmpty());
    const QDateTime at = QDateTime::currentDateTime();
    panel.addEvent(at, "fall", "individual 4: tilt 0.7 rad");
    panel.addEvent(at, "cooldown", "servos cooled to 49 C; torque on again");
    QCOMPARE(panel.eventCount(), 2);
  }
};

QTEST_MAIN(SupervisorPanelTest)
#include "supervisor_panel_test.moc"
