#pragma once
// Undo and redo by inverse actions: every applied edit leaves its resolved action (for redo)
// and its inverse (for undo), both plain EditActions. Undo applies the inverses, redo the
// resolved actions, so both restore the exact earlier state. Edits recorded while a group is
// open (a drag gesture: many small moves) form one step; within a group, consecutive edits of
// the same widget or control point are coalesced to the first inverse and the last action.
#include <cstddef>
#include <vector>

#include "widgets/edit_action.h"

namespace tfwb {

class UndoHistory {
 public:
  explicit UndoHistory(std::size_t max_steps = 1000) : max_steps_(max_steps) {}

  // Records an edit already applied to the document; clears the redo steps.
  void record(AppliedEdit edit);
  // Groups nest; the step closes with the outermost end_group().
  void begin_group();
  void end_group();
  bool in_group() const { return group_depth_ > 0; }

  bool can_undo() const { return !undo_.empty(); }
  bool can_redo() const { return !redo_.empty(); }
  // Apply one step to `doc` (closing an open group first); false when there is none.
  bool undo(TfDocument& doc);
  bool redo(TfDocument& doc);

  std::size_t undo_steps() const { return undo_.size(); }
  std::size_t redo_steps() const { return redo_.size(); }
  void clear();

 private:
  struct Step {
    std::vector<EditAction> forward;  // in application order
    std::vector<EditAction> inverse;  // in application order (newest edit's inverse first)
  };
  std::vector<Step> undo_, redo_;
  std::size_t max_steps_;
  int group_depth_ = 0;
  bool group_open_step_ = false;  // the last undo step belongs to the open group
};

}  // namespace tfwb
