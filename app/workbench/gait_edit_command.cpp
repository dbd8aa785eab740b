#include "app/workbench/gait_edit_command.h"

namespace dyret {

GaitEditCommand::GaitEditCommand(GaitParams before, GaitParams after, Kind kind, Apply apply)
    : before_(std::move(before)), after_(std::move(after)), kind_(kind), apply_(std::move(apply)) {
  setText(kind == kSlider ? QObject::tr("change gait parameter")
                          : QObject::tr("move control point"));
}

void GaitEditCommand::redo() {
  if (first_redo_) {
    first_redo_ = false;
    return;
  }
  apply_(after_);
}

bool GaitEditCommand::mergeWith(const QUndoCommand* other) {
  const auto* edit = static_cast<const GaitEditCommand*>(other);
  if (edit->kind_ != kSlider || kind_ != kSlider) {
    return false;
  }
  after_ = edit->after_;
  return true;
}

}  // namespace dyret
