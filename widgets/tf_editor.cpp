#include "widgets/tf_editor.h"

#include <stdexcept>

#include "widgets/rasterize.h"

namespace tfwb {

TfEditor::TfEditor(TfDocument doc) : doc_(std::move(doc)) {
  if (const std::string p = document_problem(doc_); !p.empty()) throw std::invalid_argument("TfEditor: " + p);
}

void TfEditor::apply(const EditAction& action) { history_.record(tfwb::apply(doc_, action)); }

const TfTable1D& TfEditor::table_1d(double l0) {
  if (revision_1d_ != doc_.revision || l0_1d_ != l0) {
    table_1d_ = rasterize_1d(doc_, doc_.resolution.entries_1d, l0);
    revision_1d_ = doc_.revision, l0_1d_ = l0, ++builds_;
  }
  return table_1d_;
}

const TfTable2D& TfEditor::table_2d(double l0) {
  if (revision_2d_ != doc_.revision || l0_2d_ != l0) {
    table_2d_ = rasterize_2d(doc_, doc_.resolution.value_bins, doc_.resolution.gradient_bins, l0);
    revision_2d_ = doc_.revision, l0_2d_ = l0, ++builds_;
  }
  return table_2d_;
}

}  // namespace tfwb
