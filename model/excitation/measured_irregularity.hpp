#pragma once
// Measured irregularity data held in memory (docs/model.md §8): distance and the four rail channels, SI.
// Reading files is the harness's job (tools/harness/excitation/measured_irregularity_csv.hpp);
// this validates the arrays and builds the queryable table.
//
// Between samples: cubic Hermite (C¹) with nodal slopes from the three-point, second-order
// finite difference on the (possibly non-uniform) grid, one-sided three-point at the ends.
// Outside [s.front(), s.back()] the track is perfect (zero), see sampled_irregularity.hpp.
#include <vector>

#include "model/excitation/sampled_irregularity.hpp"

namespace ttdyn::excitation {

struct MeasuredIrregularityData {
  std::vector<double> s;               // m, strictly increasing
  std::vector<double> left_vertical;   // m, + = dip
  std::vector<double> right_vertical;  // m
  std::vector<double> left_lateral;    // m, + = right
  std::vector<double> right_lateral;   // m
  // Equal lengths, ≥ 2 samples, finite values, strictly increasing s; throws std::invalid_argument
  // naming the array and the sample index.
  void validate() const;
};

class MeasuredIrregularity final : public Irregularity {
 public:
  explicit MeasuredIrregularity(const MeasuredIrregularityData& data);
  WheelsetIrregularity at(double s) const noexcept override { return table_.at(s); }
  const SampledIrregularity& table() const { return table_; }
  double first() const { return table_.first(); }
  double last() const { return table_.last(); }

 private:
  SampledIrregularity table_;
};

// Nodal slopes of samples y(s) for the Hermite table (see above).
std::vector<double> finite_difference_slopes(const std::vector<double>& s, const std::vector<double>& y);

}  // namespace ttdyn::excitation
