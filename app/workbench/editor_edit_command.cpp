#include "app/workbench/editor_edit_command.h"

namespace dyret {

EditorEditCommand::EditorEditCommand(EditorState before, EditorState after, QString control,
                                     QString text, Apply apply)
    : before_(std::move(before)),
      after_(std::move(after)),
      control_(std::move(control)),
      apply_(std::move(apply)) {
  setText(text);
}

void EditorEditCommand::redo() {
  if (first_redo_) {
    first_redo_ = false;
    return;
  }
  apply_(after_);
}

bool EditorEditCommand::mergeWith(const QUndoCommand* other) {
  const auto* edit = static_cast<const EditorEditCommand*>(other);
  // A control point dragged twice is two edits: each drag ends with the mouse button released.
  if (edit->control_ != control_ || control_.startsWith("point")) {
    return false;
  }
  after_ = edit->after_;
  return true;
}

}  // namespace dyret
