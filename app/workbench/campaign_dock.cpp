#include "app/workbench/campaign_dock.h"

#include <QHeaderView>
#include <QLabel>
#include <QSplitter>
#include <QSvgRenderer>
#include <QSvgWidget>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>

#include "app/workbench/campaign_reader.h"

namespace dyret {

namespace {

constexpr int kRefreshMs = 3000;

QTableWidgetItem* cell(const QString& text) {
  auto* item = new QTableWidgetItem(text);
  item->setFlags(item->flags() & ~Qt::ItemIsEditable);
  return item;
}

}  // namespace

CampaignDock::CampaignDock(QWidget* parent) : QWidget(parent), reader_(new CampaignReader) {
  registerWorkbenchMetaTypes();
  auto* layout = new QVBoxLayout(this);
  title_ = new QLabel(tr("No campaign shown: File > Open campaign..."), this);
  title_->setObjectName("campaignTitle");
  layout->addWidget(title_);
  auto* splitter = new QSplitter(Qt::Horizontal, this);
  table_ = new QTableWidget(0, 5, splitter);
  table_->setObjectName("campaignRuns");
  table_->setHorizontalHeaderLabels(
      {tr("run"), tr("group"), tr("state"), tr("evaluations"), tr("hypervolume")});
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setToolTip(tr("Double-click a run (or press Enter) to open it in the evolution dock"));
  table_->setMinimumWidth(380);
  plots_ = new QTabWidget(splitter);
  plots_->setObjectName("campaignPlots");
  splitter->setStretchFactor(0, 1);
  splitter->setStretchFactor(1, 2);
  splitter->setSizes({400, 800});  // the plots get the room; the table scrolls
  layout->addWidget(splitter, 1);
  summary_ = new QLabel(this);
  summary_->setWordWrap(true);
  layout->addWidget(summary_);

  const auto openRow = [this](int row) {
    const QTableWidgetItem* item = table_->item(row, 0);
    if (item == nullptr) {
      return;
    }
    const QString path = item->data(Qt::UserRole).toString();
    if (item->data(Qt::UserRole + 1).toBool()) {
      emit openRunRequested(path);
    } else {
      emit message(tr("%1 has not started yet").arg(item->text()));
    }
  };
  connect(table_, &QTableWidget::cellDoubleClicked, this,
          [openRow](int row, int) { openRow(row); });
  connect(table_, &QTableWidget::cellActivated, this, [openRow](int row, int) { openRow(row); });

  reader_->moveToThread(&reader_thread_);
  connect(&reader_thread_, &QThread::finished, reader_, &QObject::deleteLater);
  reader_thread_.start();
  connect(reader_, &CampaignReader::loaded, this, &CampaignDock::showSnapshot);
  connect(reader_, &CampaignReader::failed, this, [this](const QString& dir, const QString& text) {
    if (dir == dir_) {
      title_->setText(tr("Cannot read %1: %2").arg(dir, text));
      emit message(text);
      ++reads_shown_;
    }
  });
  timer_.setInterval(kRefreshMs);
  connect(&timer_, &QTimer::timeout, this, &CampaignDock::refresh);
}

CampaignDock::~CampaignDock() {
  reader_thread_.quit();
  reader_thread_.wait();
}

void CampaignDock::openCampaign(const QString& dir) {
  dir_ = dir;
  title_->setText(tr("Reading %1 ...").arg(dir));
  refresh();
  timer_.start();
}

void CampaignDock::refresh() {
  if (!dir_.isEmpty()) {
    reader_->request(dir_);
  }
}

QString CampaignDock::title() const {
  return title_->text();
}

void CampaignDock::showSnapshot(const CampaignSnapshot& snapshot) {
  if (snapshot.dir != dir_) {
    return;  // an older folder's read
  }
  ++reads_shown_;
  title_->setText(snapshot.title);
  summary_->setText(snapshot.summary);
  const int selected = table_->currentRow();
  table_->setRowCount(snapshot.runs.size());
  for (int row = 0; row < snapshot.runs.size(); ++row) {
    const CampaignSnapshot::Run& run = snapshot.runs[row];
    auto* name = cell(run.name);
    name->setData(Qt::UserRole, run.path);
    // A run with a readable file opens; one not started (or unreadable) says so instead.
    name->setData(Qt::UserRole + 1, run.state == CampaignRunStatus::State::kFinished ||
                                        run.state == CampaignRunStatus::State::kUnfinished);
    table_->setItem(row, 0, name);
    table_->setItem(row, 1, cell(run.group));
    auto* state = cell(QString::fromLatin1(stateName(run.state)));
    if (!run.problem.isEmpty()) {
      state->setToolTip(run.problem);
    }
    table_->setItem(row, 2, state);
    table_->setItem(
        row, 3, cell(QStringLiteral("%1 / %2").arg(run.evaluations).arg(run.evaluations_planned)));
    table_->setItem(
        row, 4,
        cell(run.evaluations > 0 ? QString::number(run.hypervolume, 'f', 4) : QStringLiteral("-")));
  }
  if (selected >= 0 && selected < table_->rowCount()) {
    table_->setCurrentCell(selected, 0);
  }
  // The plots, one tab each, kept where they are so the tab shown stays shown.
  for (int i = 0; i < snapshot.plots.size(); ++i) {
    const auto& [name, svg] = snapshot.plots[i];
    QSvgWidget* widget = nullptr;
    if (i < plots_->count() && plots_->tabText(i) == name) {
      widget = static_cast<QSvgWidget*>(plots_->widget(i));
    } else {
      widget = new QSvgWidget;
      plots_->insertTab(i, widget, name);
    }
    widget->load(svg);
    widget->renderer()->setAspectRatioMode(Qt::KeepAspectRatio);  // axes and text undistorted
  }
  while (plots_->count() > snapshot.plots.size()) {
    QWidget* extra = plots_->widget(plots_->count() - 1);
    plots_->removeTab(plots_->count() - 1);
    delete extra;
  }
  if (snapshot.all_finished) {
    timer_.stop();  // nothing will change any more
  }
}

}  // namespace dyret
