// The terrain dock on a real baseline file: its map as a heat map, a cell clicked plays that
// morphology, and an adaptation run on a short course arrives walk by walk.
#include <QComboBox>
#include <QDir>
#include <QLabel>
#include <QSignalSpy>
#include <QTableWidget>
#include <QtTest>
#include <fstream>

#include "app/workbench/metatypes.h"
#include "app/workbench/terrain_dock.h"
#include "widgets/cot_heat_map.h"
#include "widgets/terrain_features_plot.h"

namespace {

QString scratch(const QString& name) {
  const QString dir = QDir::temp().filePath("dyret-test-terrain-dock-" + name);
  QDir(dir).removeRecursively();
  QDir().mkpath(dir);
  return dir;
}

/// A baseline of concrete and sand, four walks per cell, whose cost of transport grows with the
/// tibia on concrete and falls with it on sand.
QString writeBaseline(const QString& dir) {
  const QString path = dir + "/base.db";
  dyret::BaselineManifest manifest;
  manifest.robot = "dyret-2019";
  manifest.protocol = "final";
  manifest.surfaces = {"concrete", "sand"};
  manifest.seeds = 4;
  manifest.frequency_hz = 0.25;
  const auto store = dyret::BaselineStore::createOrResume(path.toStdString(), manifest);
  for (int cell = 0; cell < 25; ++cell) {
    const int tibia = cell / 5;
    for (int seed = 1; seed <= 4; ++seed) {
      for (const bool sand : {false, true}) {
        dyret::BaselineWalk w;
        w.cell = cell;
        w.surface = sand ? "sand" : "concrete";
        w.seed = seed;
        w.status = "ok";
        w.speed_m_per_min = 3.0;
        w.cost_of_transport = (sand ? 14.0 - tibia : 10.0 + tibia) + 0.1 * seed;
        w.roughness_mse_mm2 = (sand ? 35.0 : 3.0) + seed;
        w.hardness = (sand ? 140.0 : 105.0) + 2 * seed;
        store->add(w);
      }
    }
  }
  return path;
}

}  // namespace

class TerrainDockTest : public QObject {
  Q_OBJECT

 private slots:
  void showsTheBaselinesMapAndPlaysAClickedCell() {
    const QString dir = scratch("map");
    dyret::TerrainDock dock;
    dock.resize(1300, 450);
    dock.show();
    QVERIFY(dock.openBaseline(writeBaseline(dir)));
    auto* map_at = dock.findChild<QComboBox*>("mapAt");
    QCOMPARE(map_at->count(), 2);
    QVERIFY(map_at->itemText(0).startsWith("concrete's terrain"));
    const dyret::CotHeatMapData& data = dock.heatMap()->data();
    for (const dyret::CotPrediction& p : data.predictions) {
      QVERIFY(p.known());
    }
    // On concrete's features the short tibias are cheapest.
    QVERIFY(data.predictions[0].cot < data.predictions[20].cot);

    QSignalSpy played(&dock, &dyret::TerrainDock::candidateRequested);
    const QPoint centre = dock.heatMap()->cellRect({2, 2}).center().toPoint();
    QTest::mouseClick(dock.heatMap(), Qt::LeftButton, {}, centre);
    QCOMPARE(played.count(), 1);
    const auto morphology = played.at(0).at(1).value<dyret::Morphology>();
    QCOMPARE(morphology.leg(dyret::Leg::kFrontLeft).femur_mm, 25.0);
    QCOMPARE(morphology.leg(dyret::Leg::kBackRight).tibia_mm, 40.0);
  }

  void aBadBaselineFileIsNamedAndNothingIsShown() {
    const QString dir = scratch("bad");
    std::ofstream((dir + "/text.db").toStdString()) << "not a database\n";
    dyret::TerrainDock dock;
    QSignalSpy said(&dock, &dyret::TerrainDock::message);
    QVERIFY(!dock.openBaseline(dir + "/text.db"));
    QCOMPARE(said.count(), 1);
    QVERIFY(said.at(0).at(0).toString().contains("text.db"));
    QVERIFY(dock.baselinePath().isEmpty());
  }

  void anAdaptationRunArrivesWalkByWalk() {
    const QString dir = scratch("adapt");
    const QString baseline = writeBaseline(dir);
    const QString course = dir + "/short.yaml";
    std::ofstream(course.toStdString()) << "format: dyret-course/1\nname: short\nstrips:\n"
                                           "  - {surface: concrete, length_m: 0.3}\n"
                                           "  - {surface: sand, length_m: 0.3}\n";
    dyret::TerrainDock dock;
    dock.resize(1300, 450);
    dock.show();
    QVERIFY(dock.openBaseline(baseline));
    QSignalSpy finished(&dock, &dyret::TerrainDock::adaptationFinished);
    dock.startAdaptation(course, dyret::AdaptationPolicy::kAdaptive, 3);
    QVERIFY(dock.running());
    QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 90000);
    QVERIFY(!dock.running());
    const auto& walks = dock.iterations();
    QVERIFY(!walks.empty());
    QCOMPARE(dock.walkTable()->rowCount(), static_cast<int>(walks.size()));
    QCOMPARE(dock.featuresPlot()->points(), walks.size());
    QCOMPARE(walks[0].surface, std::string("concrete"));
    QVERIFY(walks[0].measured.roughness_mse_mm2.has_value());
    // The newest walk is shown: its cell ringed, the path through the cells walked.
    const dyret::CotHeatMapData& data = dock.heatMap()->data();
    QVERIFY(data.current.has_value());
    QCOMPARE(*data.current, walks.back().cell);
    QCOMPARE(data.path.size(), walks.size() + 1);
    QVERIFY(finished.at(0).at(0).toString().contains("adaptive on short"));
    // Selecting the first walk shows the map as queried then.
    dock.walkTable()->setCurrentCell(0, 0);
    QCOMPARE(*dock.heatMap()->data().current, walks[0].cell);
    QVERIFY(dock.heatMap()->data().caption.startsWith("Walk 0 on concrete"));
  }
};

QTEST_MAIN(TerrainDockTest)
#include "terrain_dock_test.moc"
