#pragma once

#include <QString>
#include <QUndoCommand>
#include <functional>

#include "engine/gait/gait_params.h"
#include "engine/model/morphology.h"

namespace dyret {

/// What the editor shows: the gait and the leg lengths, undone and redone together.
struct EditorState {
  GaitParams gait;
  Morphology morphology;
};

/// One edit in the editor (a gait parameter, a control point, a leg length), undoable.
/// Consecutive edits of the same control merge into one (a slider dragged through many values);
/// an edit of another control is a step of its own.
class EditorEditCommand : public QUndoCommand {
 public:
  using Apply = std::function<void(const EditorState&)>;

  /// @param control what was edited ("gait.step_height_mm", "morphology.FL_femur", "point P3")
  EditorEditCommand(EditorState before, EditorState after, QString control, QString text,
                    Apply apply);

  void undo() override { apply_(before_); }
  void redo() override;
  int id() const override { return 1; }
  bool mergeWith(const QUndoCommand* other) override;
  const QString& control() const { return control_; }

 private:
  EditorState before_;
  EditorState after_;
  QString control_;
  Apply apply_;
  bool first_redo_{true};  ///< the edit is already shown when the command is pushed
};

}  // namespace dyret
