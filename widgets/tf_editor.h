#pragma once
// The editing session a GUI holds: one TfDocument, its undo history, and the lookup tables,
// rebuilt lazily and only when the document's revision changed (as Inviwo does).
#include <cstddef>
#include <cstdint>

#include "classify/tf/tf_table.h"
#include "widgets/edit_action.h"
#include "widgets/tf_document.h"
#include "widgets/undo_history.h"

namespace tfwb {

class TfEditor {
 public:
  explicit TfEditor(TfDocument doc = default_document());

  const TfDocument& document() const { return doc_; }

  // Applies an action and records it for undo (into the open gesture, if any). Throws like
  // apply() and then changes nothing.
  void apply(const EditAction& action);

  // A gesture (mouse down .. mouse up) is one undo step.
  void begin_gesture() { history_.begin_group(); }
  void end_gesture() { history_.end_group(); }

  bool can_undo() const { return history_.can_undo(); }
  bool can_redo() const { return history_.can_redo(); }
  bool undo() { return history_.undo(doc_); }
  bool redo() { return history_.redo(doc_); }
  const UndoHistory& history() const { return history_; }

  // The document's tables at its resolution, for reference length l0 (mm).
  const TfTable1D& table_1d(double l0 = 1.0);
  const TfTable2D& table_2d(double l0 = 1.0);
  std::size_t table_builds() const { return builds_; }  // how many rasterizations ran

 private:
  TfDocument doc_;
  UndoHistory history_;
  TfTable1D table_1d_;
  TfTable2D table_2d_;
  std::uint64_t revision_1d_ = ~std::uint64_t{0}, revision_2d_ = ~std::uint64_t{0};
  double l0_1d_ = 0.0, l0_2d_ = 0.0;
  std::size_t builds_ = 0;
};

}  // namespace tfwb
