// The editor widgets: sliders change the gait and the morphology they show and emit it.
#include <QApplication>
#include <QCheckBox>
#include <QLabel>
#include <QMouseEvent>
#include <QDoubleSpinBox>
#include <QSignalSpy>
#include <QSlider>
#include <QtTest>

#include "engine/kinematics/gait_analysis.h"
#include "widgets/feasibility_panel.h"
#include "widgets/gait_panel.h"
#include "widgets/robot_view.h"
#include "widgets/spline_editor.h"
#include "widgets/morphology_panel.h"
#include "widgets/orbit_camera.h"

Q_DECLARE_METATYPE(dyret::GaitParams)
Q_DECLARE_METATYPE(dyret::Morphology)

class WidgetsTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    qRegisterMetaType<dyret::GaitParams>();
    qRegisterMetaType<dyret::Morphology>();
  }

  void gaitSliderChangesTheGait() {
    dyret::GaitPanel panel;
    panel.show();
    QSignalSpy changed(&panel, &dyret::GaitPanel::gaitChanged);
    QSlider* frequency = panel.slider("frequency_hz");
    QVERIFY(frequency != nullptr);
    frequency->setValue(frequency->maximum());
    QCOMPARE(changed.count(), 1);
    const auto gait = qvariant_cast<dyret::GaitParams>(changed.at(0).at(0));
    QCOMPARE(std::get<dyret::HighLevelGait>(gait).frequency_hz, 2.0);
    QCOMPARE(panel.spinBox("frequency_hz")->value(), 2.0);
    // Typing in the spin box moves the slider too.
    panel.spinBox("step_length_mm")->setValue(150.0);
    QCOMPARE(std::get<dyret::HighLevelGait>(panel.gait()).step_length_mm, 150.0);
    QCOMPARE(panel.slider("step_length_mm")->value(), 500);
    // setGait shows without emitting.
    panel.setGait(dyret::HighLevelGait{});
    QCOMPARE(changed.count(), 2);
    // Problems show in place.
    panel.markProblems({"frequency_hz"});
    QVERIFY(panel.slider("frequency_hz")->styleSheet().contains("#d03030"));
    QVERIFY(panel.slider("step_length_mm")->styleSheet().isEmpty());
  }

  void theComplexityRowIsTheVariableComplexityControllersOnly() {
    dyret::GaitPanel panel;
    panel.show();
    QVERIFY(!panel.complexityRow()->isVisible());
    panel.setGait(dyret::VariableComplexityGait{});
    QVERIFY(panel.complexityRow()->isVisible());
    QVERIFY(panel.complexityRow()->findChildren<QLabel*>().at(0)->text().endsWith("%"));
    // The lift duration says what it is a share of.
    QVERIFY(panel.spinBox("lift_duration")->suffix().contains("period"));
  }

  void aLiftDurationTheRobotIgnoresSaysSo() {
    dyret::GaitPanel panel;
    panel.show();
    QVERIFY(!panel.slider("lift_duration")->toolTip().contains("does not use it"));
    panel.setFixedLiftDuration(0.1);  // dyret-2018's controller
    QVERIFY2(panel.slider("lift_duration")->toolTip().contains("lifts each foot for 10 %"),
             qPrintable(panel.slider("lift_duration")->toolTip()));
    // The value still edits the gait.
    QSignalSpy changed(&panel, &dyret::GaitPanel::gaitChanged);
    panel.spinBox("lift_duration")->setValue(0.15);
    QCOMPARE(changed.count(), 1);
    QCOMPARE(std::get<dyret::HighLevelGait>(panel.gait()).lift_duration, 0.15);
    panel.setFixedLiftDuration(std::nullopt);
    QVERIFY(!panel.slider("lift_duration")->toolTip().contains("does not use it"));
  }

  void aDraggedPointSaysItsLimitAndTheViewGrowsForLongSteps() {
    dyret::SplineEditor editor;
    editor.resize(430, 420);
    editor.show();
    QVERIFY(QTest::qWaitForWindowExposed(&editor));
    const QPoint from = editor.sideViewPosition(0).toPoint();  // P0: half the step length
    QTest::mousePress(&editor, Qt::LeftButton, Qt::NoModifier, from);
    QMouseEvent move(QEvent::MouseMove, QPoint(editor.width() - 5, from.y()), Qt::LeftButton,
                     Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&editor, &move);
    QVERIFY2(editor.limitNote().contains("Step length at its limit: 300 mm"),
             qPrintable(editor.limitNote()));
    QTest::mouseRelease(&editor, Qt::LeftButton, Qt::NoModifier, QPoint(editor.width() - 5, from.y()));
    QVERIFY(editor.limitNote().isEmpty());
    QCOMPARE(std::get<dyret::HighLevelGait>(editor.gait()).step_length_mm, 300.0);
    // P4 is now at 150 + 50 mm: the view reaches beyond it.
    QVERIFY(editor.viewHalfWidthMm() > 200.0 + 40.0);
  }

  void feasibilityWarningsAreExplainedInPlace() {
    dyret::FeasibilityPanel panel;
    const dyret::GaitPlanner planner(dyret::HighLevelGait{}, dyret::Morphology{});
    panel.showAnalysis(dyret::analyzeGait(planner, dyret::dyretLegGeometries({})));
    bool explained = false;
    for (QLabel* label : panel.findChildren<QLabel*>()) {
      if (label->styleSheet().contains("#b07000")) {  // an orange warning
        QVERIFY2(!label->toolTip().isEmpty(), qPrintable(label->text()));
        QVERIFY(label->text().contains("<small>"));
        explained = true;
      }
    }
    QVERIFY(explained);  // the default gait has warnings, each explained
  }

  void theReadoutSaysFallenAndPausedStates() {
    dyret::RobotView view;
    view.resize(400, 300);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    auto* readout = view.findChild<QLabel*>("readout");
    QVERIFY(readout != nullptr);
    dyret::LiveReadout fallen;
    fallen.fallen = true;
    fallen.walking = true;
    view.showScene(dyret::SceneSnapshot{}, fallen);
    QTRY_VERIFY(readout->text().contains("Ctrl+R resets"));
    QVERIFY(!readout->text().contains("walking"));
    dyret::LiveReadout stopped;
    stopped.walking = true;
    stopped.status = "EMERGENCY STOPPED: torque off";
    stopped.alarm = true;
    view.showScene(dyret::SceneSnapshot{}, stopped);
    QTRY_VERIFY(readout->text().contains("EMERGENCY STOPPED"));
    QVERIFY(!readout->text().contains("walking"));
  }

  void theViewDrawsTheSceneUprightWithItsReadout() {
    dyret::RobotView view;
    view.resize(400, 300);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    dyret::SceneSnapshot scene;
    dyret::SceneShape box;
    box.size = Eigen::Vector3d(0.2, 0.2, 0.2);
    box.pose.translation() = Eigen::Vector3d(0, 0, 0.3);  // where the camera looks
    box.rgba = Eigen::Vector4f(1, 0, 0, 1);
    scene.shapes.push_back(box);
    view.showScene(scene, dyret::LiveReadout{});
    const long before = view.framesDrawn();
    QTRY_VERIFY(view.framesDrawn() > before);
    const QImage picture = view.grab().toImage();
    QCOMPARE(picture.size(), QSize(400, 300) * view.devicePixelRatioF());
    // The red box is in the middle of the picture.
    double sum_x = 0, sum_y = 0, red = 0;
    for (int y = 0; y < picture.height(); ++y) {
      for (int x = 0; x < picture.width(); ++x) {
        const QColor c = picture.pixelColor(x, y);
        if (c.red() > 100 && c.green() < 60 && c.blue() < 60) {
          sum_x += x;
          sum_y += y;
          ++red;
        }
      }
    }
    QVERIFY(red > 500);
    QVERIFY(std::abs(sum_x / red - picture.width() / 2.0) < picture.width() * 0.1);
    QVERIFY(std::abs(sum_y / red - picture.height() / 2.0) < picture.height() * 0.15);
    // Upright: the sky (the clear colour) at the top, the lit ground at the bottom.
    const QColor top = picture.pixelColor(picture.width() / 2, 2);
    const QColor bottom = picture.pixelColor(picture.width() / 2, picture.height() - 3);
    QVERIFY2(top.blue() < 70 && top.red() < 50, qPrintable(top.name()));
    QVERIFY2(bottom.lightness() > top.lightness() + 30, qPrintable(bottom.name()));
    // The readout is drawn over the picture, at its top left.
    const QColor readout = picture.pixelColor(20, 20);
    QVERIFY2(readout != top, qPrintable(readout.name()));
  }

  void theTransitionTimeUsesTheMeasuredActuatorSpeed() {
    dyret::MorphologyPanel panel;
    panel.setActuatorSpeed(1.0);
    panel.slider(0, 1)->setValue(500);  // tibia 50 mm wanted, 0 measured
    QVERIFY2(panel.transitionText().contains("at 1 mm/s"), qPrintable(panel.transitionText()));
    std::array<dyret::LegExtension, 4> legs{};
    panel.setMeasured(legs, 10.0);
    for (auto& l : legs)
      l.tibia_mm = 25.0;  // 25 mm in one second: an emulator at 25 mm/s
    panel.setMeasured(legs, 11.0);
    QVERIFY2(panel.transitionText().contains("about 1.0 s at 25 mm/s"),
             qPrintable(panel.transitionText()));
  }

  void controllerChoiceRebuildsTheFields() {
    dyret::GaitPanel panel;
    panel.setGait(dyret::VariableComplexityGait{});
    QVERIFY(panel.slider("air2_mm[2]") != nullptr);
    QVERIFY(panel.slider("step_length_mm") == nullptr);
  }

  void morphologySlidersMoveAllLegsOrOne() {
    dyret::MorphologyPanel panel;
    panel.show();
    QSignalSpy changed(&panel, &dyret::MorphologyPanel::morphologyChanged);
    panel.slider(0, 0)->setValue(250);  // femur 25 mm, all legs
    QCOMPARE(changed.count(), 1);
    for (dyret::Leg leg : dyret::kAllLegs) {
      QCOMPARE(panel.morphology().leg(leg).femur_mm, 25.0);
    }
    panel.perLegBox()->setChecked(true);
    panel.slider(2, 1)->setValue(600);  // BR tibia only
    QCOMPARE(panel.morphology().leg(dyret::Leg::kBackRight).tibia_mm, 60.0);
    QCOMPARE(panel.morphology().leg(dyret::Leg::kFrontLeft).tibia_mm, 0.0);
  }

  void orbitCameraMaths() {
    dyret::OrbitCamera camera;
    const float d = camera.distance();
    QVERIFY(std::abs((camera.eye() - camera.target()).length() - d) < 1e-4F);
    camera.zoom(2);
    QVERIFY(camera.distance() < d);
    const QVector3D before = camera.target();
    camera.pan(100, 0, 500);
    QVERIFY((camera.target() - before).length() > 0.01F);
    camera.rotate(0, 1000);  // pitch is clamped below the zenith
    QVERIFY(camera.eye().z() > camera.target().z());
    camera.reset();
    QCOMPARE(camera.distance(), d);
  }
};

QTEST_MAIN(WidgetsTest)
#include "widgets_test.moc"
