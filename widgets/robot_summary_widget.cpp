#include "widgets/robot_summary_widget.h"

#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>

#include "engine/model/morphology.h"
#include "engine/model/robot_model.h"

namespace dyret {

RobotSummaryWidget::RobotSummaryWidget(QWidget* parent)
    : QWidget(parent),
      title_(new QLabel(this)),
      details_(new QLabel(this)),
      legs_(new QTableWidget(this)) {
  QFont title_font = title_->font();
  title_font.setPointSizeF(title_font.pointSizeF() * 1.8);
  title_font.setBold(true);
  title_->setFont(title_font);
  title_->setObjectName("robotName");
  details_->setWordWrap(true);

  legs_->setColumnCount(6);
  legs_->setHorizontalHeaderLabels(
      {"Leg", "Hip (mm)", "Coxa offset (mm)", "Femur (mm)", "Tibia (mm)", "Joints"});
  legs_->verticalHeader()->hide();
  legs_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  legs_->horizontalHeader()->setStretchLastSection(true);
  legs_->setEditTriggers(QAbstractItemView::NoEditTriggers);

  auto* layout = new QVBoxLayout(this);
  layout->addWidget(title_);
  layout->addWidget(details_);
  layout->addWidget(legs_, 1);
}

void RobotSummaryWidget::showRobot(const RobotModel& model, const Morphology& morphology,
                                   const QString& source) {
  title_->setText(QString::fromStdString(model.name()));
  details_->setText(tr("%1 kg, %2 links, %3 joints — %4")
                        .arg(model.totalMassKg(), 0, 'f', 3)
                        .arg(model.links().size())
                        .arg(model.joints().size())
                        .arg(source));
  legs_->setRowCount(4);
  int row = 0;
  for (const auto& leg : model.legs()) {
    const auto& ext = morphology.leg(leg.leg);
    const auto joint_name = [&](int index) {
      return index >= 0 ? QString::fromStdString(model.joints()[index].name) : QString("-");
    };
    const QStringList cells = {
        QString::fromUtf8(legCode(leg.leg).data(), int(legCode(leg.leg).size())),
        QString("%1, %2, %3")
            .arg(1000 * leg.hip_position_m.x(), 0, 'f', 1)
            .arg(1000 * leg.hip_position_m.y(), 0, 'f', 1)
            .arg(1000 * leg.hip_position_m.z(), 0, 'f', 1),
        QString::number(leg.lengths.coxa_offset_mm, 'f', 1),
        QString::number(leg.lengths.femur_mm + ext.femur_mm, 'f', 1),
        QString::number(leg.lengths.tibia_mm + ext.tibia_mm, 'f', 1),
        QStringList{joint_name(leg.coxa_joint), joint_name(leg.femur_joint),
                    joint_name(leg.tibia_joint), joint_name(leg.femur_extension_joint),
                    joint_name(leg.tibia_extension_joint)}
            .join(' ')};
    for (int column = 0; column < cells.size(); ++column) {
      legs_->setItem(row, column, new QTableWidgetItem(cells[column]));
    }
    ++row;
  }
}

QString RobotSummaryWidget::robotName() const {
  return title_->text();
}

}  // namespace dyret
