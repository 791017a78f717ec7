#include "widgets/undo_history.h"

#include <utility>

namespace tfwb {
namespace {

// Whether `next` overwrites the same thing `last` set, so that the pair is one edit: the first
// inverse and the last action. (Both resolved: SetWidget for drags.)
bool coalesces(const EditAction& last, const EditAction& next) {
  if (const auto* a = std::get_if<SetWidget>(&last))
    if (const auto* b = std::get_if<SetWidget>(&next)) return a->widget.id == b->widget.id;
  if (const auto* a = std::get_if<MoveControlPoint>(&last))
    if (const auto* b = std::get_if<MoveControlPoint>(&next)) return a->channel == b->channel && a->index == b->index;
  if (std::holds_alternative<SetRenderSettings>(last)) return std::holds_alternative<SetRenderSettings>(next);
  if (std::holds_alternative<SetWindow>(last)) return std::holds_alternative<SetWindow>(next);
  return false;
}

}  // namespace

void UndoHistory::record(AppliedEdit edit) {
  redo_.clear();
  if (group_depth_ > 0 && group_open_step_ && !undo_.empty()) {
    Step& step = undo_.back();
    if (!step.forward.empty() && coalesces(step.forward.back(), edit.applied)) {
      step.forward.back() = std::move(edit.applied);  // keep the older inverse, which restores the state before both
      return;
    }
    step.forward.push_back(std::move(edit.applied));
    step.inverse.insert(step.inverse.begin(), std::make_move_iterator(edit.inverse.begin()),
                        std::make_move_iterator(edit.inverse.end()));
    return;
  }
  undo_.push_back(Step{{std::move(edit.applied)}, std::move(edit.inverse)});
  group_open_step_ = group_depth_ > 0;
  if (undo_.size() > max_steps_) undo_.erase(undo_.begin());
}

void UndoHistory::begin_group() {
  if (group_depth_++ == 0) group_open_step_ = false;
}

void UndoHistory::end_group() {
  if (group_depth_ > 0 && --group_depth_ == 0) group_open_step_ = false;
}

bool UndoHistory::undo(TfDocument& doc) {
  group_depth_ = 0;
  group_open_step_ = false;
  if (undo_.empty()) return false;
  Step step = std::move(undo_.back());
  undo_.pop_back();
  for (const EditAction& a : step.inverse) apply(doc, a);
  redo_.push_back(std::move(step));
  return true;
}

bool UndoHistory::redo(TfDocument& doc) {
  group_depth_ = 0;
  group_open_step_ = false;
  if (redo_.empty()) return false;
  Step step = std::move(redo_.back());
  redo_.pop_back();
  for (const EditAction& a : step.forward) apply(doc, a);
  undo_.push_back(std::move(step));
  return true;
}

void UndoHistory::clear() {
  undo_.clear();
  redo_.clear();
  group_open_step_ = false;
}

}  // namespace tfwb
