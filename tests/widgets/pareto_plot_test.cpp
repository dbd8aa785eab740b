// The Pareto plot coloured by how far apart the physics engines walked its points: offered only
// for a run that knows some disagreement, green where the engines agree, yellow at 10 %, red from
// 50 %, and back to the population's generation colour on request.
#include <QComboBox>
#include <QLabel>
#include <QtTest>

#include "widgets/pareto_plot.h"

namespace {

dyret::PlotData twoObjectiveRun() {
  dyret::PlotData data;
  data.objective_names = {"speed", "stability"};
  data.objective_titles = {"speed (m/min)", "stability"};
  for (std::int64_t id = 1; id <= 5; ++id) {
    const dyret::PlotPoint point{id, 0, {double(id), 1.0 / double(id)}};
    data.evaluations.push_back(point);
    data.population.push_back(point);
    data.front.push_back(point);
  }
  data.generations_done = 1;
  data.generations_planned = 1;
  return data;
}

int hue(const QColor& colour) {
  return colour.toHsv().hue();
}

/// The legend's entries as shown (Qwt's labels, found by class: their header is not C++20).
int legendEntries(QWidget& plot) {
  QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);
  int shown = 0;
  for (QWidget* w : plot.findChildren<QWidget*>()) {
    shown += QString(w->metaObject()->className()) == "QwtLegendLabel" && !w->isHidden();
  }
  return shown;
}

}  // namespace

class ParetoPlotTest : public QObject {
  Q_OBJECT

 private slots:
  void pointsAreColouredByDisagreementWhereTheRunKnowsIt() {
    dyret::ParetoPlot plot;
    plot.resize(800, 500);
    plot.show();
    auto* choice = plot.findChild<QComboBox*>("colour_by");
    QVERIFY(choice != nullptr);

    // No disagreement known: no choice to offer, the generation's colour.
    plot.showData(twoObjectiveRun());
    const int entries = legendEntries(plot);
    QVERIFY(!plot.canColourByDisagreement());
    QVERIFY(choice->isHidden());
    plot.setPointColour(dyret::ParetoPlot::PointColour::kEngineDisagreement);
    QCOMPARE(plot.shadedCount(), std::size_t(0));
    QVERIFY(!plot.shadeOf(1));

    // Four of the five walked in both engines.
    dyret::PlotData data = twoObjectiveRun();
    data.disagreement = {{1, 0.0}, {2, 0.1}, {3, 0.5}, {4, 1.0}};
    plot.showData(data);
    QVERIFY(plot.canColourByDisagreement());
    QVERIFY(!choice->isHidden());
    QCOMPARE(choice->currentText(), QString("engine disagreement"));
    QCOMPARE(plot.shadedCount(), std::size_t(4));
    QCOMPARE(legendEntries(plot), entries - 1);        // the colour bar tells, not the generation
    QCOMPARE(*plot.shadeOf(1), QColor(39, 174, 96));   // agree: green
    QCOMPARE(*plot.shadeOf(2), QColor(241, 196, 15));  // the transfer tolerance: yellow
    QCOMPARE(*plot.shadeOf(3), QColor(192, 57, 43));   // 50 %: red
    QCOMPARE(*plot.shadeOf(4), *plot.shadeOf(3));      // beyond the scale: its end
    QVERIFY(!plot.shadeOf(5));                         // not walked in both: stays faint
    // Between the stops the hue runs from green to red.
    data.disagreement = {{1, 0.05}, {2, 0.2}, {3, 0.35}};
    plot.showData(data);
    QVERIFY(hue(*plot.shadeOf(1)) > hue(*plot.shadeOf(2)));
    QVERIFY(hue(*plot.shadeOf(2)) > hue(*plot.shadeOf(3)));

    // The user's choice of the generation colour again.
    choice->setCurrentIndex(0);
    QMetaObject::invokeMethod(choice, "activated", Q_ARG(int, 0));
    QCOMPARE(plot.pointColour(), dyret::ParetoPlot::PointColour::kGeneration);
    QCOMPARE(plot.shadedCount(), std::size_t(0));
    QVERIFY(!plot.shadeOf(1));
    QCOMPARE(legendEntries(plot), entries);
    QCOMPARE(plot.populationTitle(), QString("population, generation 1"));
  }
};

QTEST_MAIN(ParetoPlotTest)
#include "pareto_plot_test.moc"
