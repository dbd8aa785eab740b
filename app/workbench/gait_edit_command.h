#pragma once

#include <QUndoCommand>
#include <functional>

#include "engine/gait/gait_params.h"

namespace dyret {

/// One edit of the gait in the editor, undoable. Consecutive slider edits merge into one.
class GaitEditCommand : public QUndoCommand {
 public:
  using Apply = std::function<void(const GaitParams&)>;
  enum Kind { kSlider = 1, kDrag = 2 };

  GaitEditCommand(GaitParams before, GaitParams after, Kind kind, Apply apply);

  void undo() override { apply_(before_); }
  void redo() override;
  int id() const override { return kind_ == kSlider ? kSlider : -1; }
  bool mergeWith(const QUndoCommand* other) override;

 private:
  GaitParams before_;
  GaitParams after_;
  Kind kind_;
  Apply apply_;
  bool first_redo_{true};  ///< the edit is already shown when the command is pushed
};

}  // namespace dyret
