// The evolution dock with run files written elsewhere: Resume only for a run that nobody writes
// and that is not finished; a run another process writes is shown read-only, naming the writer.
// Check transfer walks a DyRET run's front in both engines and colours the plot by it.
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QtTest>

#include <atomic>
#include <chrono>

#include "app/workbench/evolution_dock.h"
#include "engine/io/experiment_config.h"
#include "engine/sim/physics_engine.h"
#include "engine/store/engine_transfer.h"
#include "engine/store/run_report_builder.h"
#include "engine/store/run_session.h"
#include "widgets/pareto_plot.h"
#include "tests/support/run_file_edit.h"
#include "tests/support/test_paths.h"

namespace {

const std::string kConfig =
    "format: dyret-experiment/1\nproblem: zdt1\ngenes: 6\npopulation: 10\ngenerations: 3\nseed: 3\n"
    "reference: [11, 11]\n";

/// A zdt1 run, finished or stopped after 5 evaluations.
QString makeRun(const std::filesystem::path& path, bool finish) {
  auto session = dyret::startRun(path, dyret::parseExperimentConfig(kConfig, "t"), kConfig, true);
  std::atomic<bool> stop{false};
  session->run->run(&stop, [&](const dyret::RunProgress& p) {
    if (!finish && p.evaluations >= 5) {
      stop = true;
    }
  });
  return QString::fromStdString(path.string());
}

QPushButton* button(QWidget& dock, const QString& text) {
  for (auto* b : dock.findChildren<QPushButton*>()) {
    if (b->text() == text) {
      return b;
    }
  }
  return nullptr;
}

QString status(QWidget& dock) {
  QString all;
  for (auto* label : dock.findChildren<QLabel*>()) {
    all += label->text() + "\n";
  }
  return all;
}

}  // namespace

class EvolutionDockTest : public QObject {
  Q_OBJECT

 private slots:
  void resumeIsOfferedOnlyWhereItCanWork() {
    const auto dir = dyret::test::scratchDir("dock-resume");
    const QString finished = makeRun(dir / "finished.db", true);
    const QString stopped = makeRun(dir / "stopped.db", false);
    const QString written = makeRun(dir / "written.db", false);
    const double now =
        std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
    dyret::test::editRunFile(dir / "written.db",
                             "INSERT INTO writer VALUES (1, 4242, 'cluster-node-7', 'x', "
                             "'2026-01-01T00:00:00Z', " + std::to_string(now + 3600) + ", 'dyret')");

    dyret::EvolutionDock dock;
    dock.show();
    QPushButton* resume = button(dock, "Resume");
    QVERIFY(resume != nullptr);

    dock.openRun(stopped);
    QTRY_VERIFY_WITH_TIMEOUT(status(dock).contains("stopped.db: 5 evaluations"), 5000);
    QVERIFY(resume->isEnabled());

    dock.openRun(finished);
    QTRY_VERIFY_WITH_TIMEOUT(status(dock).contains("finished.db: 30 evaluations"), 5000);
    QVERIFY(status(dock).contains("finished"));
    QVERIFY(!resume->isEnabled());

    dock.openRun(written);
    QTRY_VERIFY_WITH_TIMEOUT(status(dock).contains("being written by pid 4242 on cluster-node-7"),
                             5000);
    QVERIFY(!resume->isEnabled());
  }

  void aDamagedRunIsReportedNotFatal() {
    const auto dir = dyret::test::scratchDir("dock-damaged");
    const QString path = makeRun(dir / "bad.db", false);
    dyret::test::editRunFile(dir / "bad.db", "UPDATE evaluations SET objectives = '[1,' WHERE id = 1");
    dyret::EvolutionDock dock;
    dock.show();
    dock.openRun(path);
    QTRY_VERIFY_WITH_TIMEOUT(status(dock).contains("table evaluations, row 1, field objectives"), 5000);
    // The reader is free again: a repaired file is read on the next refresh.
    dyret::test::editRunFile(dir / "bad.db", "UPDATE evaluations SET objectives = '[1, 2]' WHERE id = 1");
    dock.refresh();
    QTRY_VERIFY_WITH_TIMEOUT(status(dock).contains("bad.db: 5 evaluations"), 5000);
  }

  void checkTransferColoursTheFrontByTheEnginesDisagreement() {
    if (!dyret::physicsEngineBuilt(dyret::PhysicsEngine::kMujoco))
      QSKIP("no MuJoCo in this build");
    const auto dir = dyret::test::scratchDir("dock-transfer");
    const std::string text =
        "format: dyret-experiment/1\nproblem: dyret\nprotocol: p4\npopulation: 4\n"
        "generations: 1\nphysics: mujoco\n";
    {
      auto session =
          dyret::startRun(dir / "walks.db", dyret::parseExperimentConfig(text, "t"), text, true);
      session->run->run();
    }
    const QString zdt = makeRun(dir / "zdt.db", true);
    const QString walks = QString::fromStdString((dir / "walks.db").string());

    dyret::EvolutionDock dock;
    dock.show();
    QPushButton* check = dock.findChild<QPushButton*>("check_transfer");
    QVERIFY(check != nullptr);
    dock.openRun(zdt);  // a test problem walks in no engine
    QTRY_VERIFY_WITH_TIMEOUT(status(dock).contains("zdt.db: 30 evaluations"), 5000);
    QVERIFY(!check->isEnabled());

    dock.openRun(walks);
    QTRY_VERIFY_WITH_TIMEOUT(status(dock).contains("walks.db: 4 evaluations"), 5000);
    QVERIFY(check->isEnabled());
    QVERIFY(!dock.plot()->canColourByDisagreement());
    QSignalSpy messages(&dock, &dyret::EvolutionDock::message);
    dock.checkTransfer(1);
    QVERIFY(dock.checkingTransfer());
    QCOMPARE(check->text(), QString("Stop check"));
    QVERIFY(!button(dock, "New run...")->isEnabled());
    QTRY_VERIFY_WITH_TIMEOUT(!dock.checkingTransfer(), 60000);
    QCOMPARE(check->text(), QString("Check transfer"));

    // What the run file now holds is what the plot shows.
    const auto store = dyret::RunStore::open(dir / "walks.db", dyret::RunAccess::kRead);
    const std::size_t front = dyret::buildRunReport(*store).front.size();
    const auto held = dyret::heldDisagreements(*store);
    QCOMPARE(held.size(), front);
    QTRY_COMPARE_WITH_TIMEOUT(dock.plot()->shadedCount(), front, 5000);
    QCOMPARE(dock.plot()->pointColour(), dyret::ParetoPlot::PointColour::kEngineDisagreement);
    for (const auto& [id, disagreement] : held)
      QVERIFY(dock.plot()->shadeOf(id).has_value());
    int flagged = 0;
    for (const auto& [id, disagreement] : held)
      flagged += disagreement > 0.1;
    QVERIFY(messages.last().at(0).toString().contains(
        QString("%1 of %2 front gaits flagged").arg(flagged).arg(front)));
  }
};

QTEST_MAIN(EvolutionDockTest)
#include "evolution_dock_test.moc"
