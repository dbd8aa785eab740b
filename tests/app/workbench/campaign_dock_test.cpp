// The campaign dock on a real campaign folder: its runs and the report's plots are shown, a
// campaign still running is re-read, and double-clicking a run opens it in the evolution dock.
#include <QDir>
#include <QDockWidget>
#include <QSignalSpy>
#include <QSvgRenderer>
#include <QSvgWidget>
#include <QTabWidget>
#include <QTableWidget>
#include <QtTest>
#include <fstream>

#include "app/workbench/campaign_dock.h"
#include "app/workbench/evolution_dock.h"
#include "app/workbench/main_window.h"
#include "engine/campaign/campaign_runner.h"

namespace {

/// A zdt1 campaign (2 groups x 2 seeds) prepared in a fresh folder; returns the folder.
dyret::CampaignFolder prepareZdtCampaign(const QString& name) {
  const QString root = QDir::temp().filePath("dyret-test-campaign-dock-" + name);
  QDir(root).removeRecursively();
  QDir().mkpath(root);
  const std::filesystem::path dir = root.toStdString();
  std::ofstream(dir / "base.yaml")
      << "format: dyret-experiment/1\nproblem: zdt1\npopulation: 8\ngenerations: 3\nseed: 1\n";
  std::ofstream(dir / "sweep.yaml") << "format: dyret-campaign/1\nname: zdt\nbase: base.yaml\n"
                                    << "grid:\n  genes: [3, 12]\n  seed: [1, 2]\n";
  return dyret::prepareCampaignFolder(dir / "sweep.yaml", dir / "out");
}

}  // namespace

class CampaignDockTest : public QObject {
  Q_OBJECT

 private slots:
  void showsTheRunsAndThePlotsAndFollowsARunningCampaign() {
    const dyret::CampaignFolder folder = prepareZdtCampaign("follow");
    dyret::CampaignDock dock;
    dock.resize(1200, 500);
    dock.show();
    dock.openCampaign(QString::fromStdString(folder.dir.string()));
    QTRY_VERIFY_WITH_TIMEOUT(dock.readsShown() >= 1, 10000);
    QCOMPARE(dock.runTable()->rowCount(), 4);
    QCOMPARE(dock.runTable()->item(0, 0)->text(), QString("genes-3_seed-1"));
    QCOMPARE(dock.runTable()->item(3, 1)->text(), QString("genes=12"));
    QCOMPARE(dock.runTable()->item(0, 2)->text(), QString("not started"));
    QVERIFY(dock.title().contains("0 of 4 runs finished"));

    // Two runs finish: the next read shows them, the plots come with them.
    dyret::CampaignRunOptions options;
    std::atomic<bool> stop{false};
    options.stop = &stop;
    options.on_event = [&stop](const dyret::CampaignEvent& e) {
      if (e.kind == dyret::CampaignEvent::Kind::kFinished && e.runs_finished == 2) {
        stop = true;
      }
    };
    dyret::runCampaign(folder, options);
    const int before = dock.readsShown();
    dock.refresh();
    QTRY_VERIFY_WITH_TIMEOUT(dock.readsShown() > before, 10000);
    QVERIFY2(dock.title().contains("2 of 4 runs finished"), qPrintable(dock.title()));
    QCOMPARE(dock.runTable()->item(1, 2)->text(), QString("finished"));
    QCOMPARE(dock.runTable()->item(1, 3)->text(), QString("24 / 24"));
    QVERIFY(dock.plotTabs()->count() >= 1);
    QCOMPARE(dock.plotTabs()->tabText(0), QString("hypervolume"));
    auto* plot = qobject_cast<QSvgWidget*>(dock.plotTabs()->widget(0));
    QVERIFY(plot != nullptr);
    QVERIFY(plot->renderer()->isValid());

    // The rest: every plot of the report is there, and the dock stops re-reading.
    dyret::runCampaign(folder, {});
    dock.refresh();
    QTRY_VERIFY_WITH_TIMEOUT(dock.title().contains("4 of 4 runs finished"), 10000);
    QStringList tabs;
    for (int i = 0; i < dock.plotTabs()->count(); ++i) {
      tabs << dock.plotTabs()->tabText(i);
    }
    QCOMPARE(tabs, QStringList({"hypervolume", "budgets", "discriminant-1-all"}));
  }

  void aDoubleClickedRunOpensInTheEvolutionDock() {
    const dyret::CampaignFolder folder = prepareZdtCampaign("open");
    dyret::runCampaign(folder, {});
    dyret::MainWindow window(DYRET_RESOURCE_DIR_FOR_TESTS "/robots/dyret/dyret.urdf");
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    window.openCampaign(QString::fromStdString(folder.dir.string()));
    dyret::CampaignDock* dock = window.campaignDock();
    QTRY_VERIFY_WITH_TIMEOUT(dock->readsShown() >= 1, 10000);
    QVERIFY(dock->isVisible());
    QTableWidget* table = dock->runTable();
    QTRY_VERIFY(table->rowCount() == 4);
    const QRect cell = table->visualItemRect(table->item(2, 0));
    // A double-click is a press, a release and a second press that Qt reports as double.
    QTest::mouseClick(table->viewport(), Qt::LeftButton, Qt::NoModifier, cell.center());
    QTest::mouseDClick(table->viewport(), Qt::LeftButton, Qt::NoModifier, cell.center());
    const QString expected =
        QString::fromStdString((folder.dir / "runs" / "genes-12_seed-1.db").string());
    QTRY_COMPARE_WITH_TIMEOUT(window.evolutionDock()->runPath(), expected, 5000);
    QTRY_VERIFY(window.evolutionDock()->isVisible());
  }

  void aRunNotStartedSaysSoInsteadOfOpening() {
    const dyret::CampaignFolder folder = prepareZdtCampaign("unstarted");
    dyret::CampaignDock dock;
    dock.show();
    QSignalSpy opened(&dock, &dyret::CampaignDock::openRunRequested);
    QSignalSpy said(&dock, &dyret::CampaignDock::message);
    dock.openCampaign(QString::fromStdString(folder.dir.string()));
    QTRY_VERIFY_WITH_TIMEOUT(dock.readsShown() >= 1, 10000);
    dock.runTable()->setCurrentCell(0, 0);
    dock.runTable()->setFocus();
    QTest::keyClick(dock.runTable(), Qt::Key_Return);
    QTRY_COMPARE(said.count(), 1);
    QCOMPARE(opened.count(), 0);
    QVERIFY(said.first().first().toString().contains("not started"));
  }

  void aFolderThatIsNoCampaignIsSaid() {
    dyret::CampaignDock dock;
    dock.openCampaign(QDir::temp().filePath("dyret-no-such-campaign"));
    QTRY_VERIFY_WITH_TIMEOUT(dock.readsShown() >= 1, 10000);
    QVERIFY2(dock.title().contains("no such campaign folder"), qPrintable(dock.title()));
  }
};

QTEST_MAIN(CampaignDockTest)
#include "campaign_dock_test.moc"
