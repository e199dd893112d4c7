#pragma once
// Reading measured irregularity files (docs/model.md §8) into model::excitation data.
//
// Format: CSV, '#' lines are comments, first other line is the header, one column per field as
// name[unit]. Required columns (any order, each exactly once):
//   s[m], left_vertical[m|mm], right_vertical[m|mm], left_lateral[m|mm], right_lateral[m|mm]
// Optional columns that are accepted and ignored (what `ttdyn irregularity` writes besides the
// rails): vertical_profile, alignment, cross_level, gauge. Any other column, a unit other than
// m (or mm for the irregularity columns, converted ×1e-3), a row with the wrong number of fields,
// a value that is not a finite number, or a distance that does not increase strictly is refused
// with an InputError "file:line: column: what".
// Signs as in docs/model.md §3: vertical + = dip (z down), lateral + = to the right.
#include <string>

#include "model/excitation/measured_irregularity.hpp"

namespace ttdyn::harness {

excitation::MeasuredIrregularityData read_measured_irregularity_csv(const std::string& path);

}  // namespace ttdyn::harness
