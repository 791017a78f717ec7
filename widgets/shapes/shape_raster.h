#pragma once
// What a 2D shape's row loop (ShapeTraits<T>::add_row) works on: the grid's columns s_i =
// i / (ns - 1), the columns its support covers, and what it tabulated per column once
// (prepare_rows) so that each row costs a few operations per covered cell. rasterize.cpp drives
// it; internal to the widgets layer.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace tfwb {

struct CellRange {
  std::size_t lo, hi;  // inclusive; empty when lo > hi
};

// The grid nodes i / (n - 1) inside [lo, hi] (rounded outwards: callers evaluate the shape there).
inline CellRange cells_of(double lo, double hi, std::size_t n) {
  const double last = static_cast<double>(n - 1);
  return {static_cast<std::size_t>(std::max(0.0, std::floor(lo * last))),
          std::min(n - 1, static_cast<std::size_t>(std::max(0.0, std::ceil(hi * last))))};
}

struct RowGrid {
  std::size_t ns = 2;             // columns of the table
  double last_s = 1.0;            // ns - 1
  CellRange columns{1, 0};        // those the support covers
  std::vector<double> per_column;  // what prepare_rows tabulated, for columns.lo .. columns.hi

  double s(std::size_t i) const { return static_cast<double>(i) / last_s; }
  // Fills per_column with f_of_s at each covered column.
  template <class F>
  void tabulate(F&& f_of_s) {
    if (columns.lo > columns.hi) return;
    per_column.resize(columns.hi - columns.lo + 1);
    for (std::size_t i = columns.lo; i <= columns.hi; ++i) per_column[i - columns.lo] = f_of_s(s(i));
  }
};

}  // namespace tfwb
