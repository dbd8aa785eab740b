// The evolution dock with run files written elsewhere: Resume only for a run that nobody writes
// and that is not finished; a run another process writes is shown read-only, naming the writer.
#include <QLabel>
#include <QPushButton>
#include <QtTest>

#include <atomic>
#include <chrono>

#include "app/workbench/evolution_dock.h"
#include "engine/io/experiment_config.h"
#include "engine/store/run_session.h"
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
};

QTEST_MAIN(EvolutionDockTest)
#include "evolution_dock_test.moc"
