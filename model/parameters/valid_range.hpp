#pragma once
// The valid range of a numeric parameter: closed or open bounds, with the reason for them, which the
// out-of-range message quotes. A magnitude (mass, stiffness, length, time) is positive by its nature;
// a bounded range is a judgement and must say what it rests on (a standard, the physics, the model's
// own validity or storage), so `between` requires the reason. Shared by every parameter table of the
// model and by the harness's reads (docs/model.md §1: `parameters` depends on no other part).
#include <optional>
#include <string>

namespace ttdyn::parameters {

struct ValidRange {
  std::optional<double> min, max;
  bool min_exclusive = false, max_exclusive = false;
  const char* why = nullptr;

  static constexpr ValidRange positive() { return {0.0, std::nullopt, true, false, nullptr}; }
  static constexpr ValidRange non_negative() { return {0.0, std::nullopt, false, false, nullptr}; }
  static ValidRange between(double lo, double hi, const char* why) {
    return {lo, hi, false, false, why};
  }
  // (lo, hi]: a bounded magnitude that must not be zero (a gauge height, a friction coefficient).
  static ValidRange above_up_to(double lo, double hi, const char* why) {
    return {lo, hi, true, false, why};
  }
  // A chainage or position along the line [m] (signed: a line may start before 0).
  static ValidRange along_line() {
    return between(-1.0e7, 1.0e7, "a position along the line within 10 000 km of its origin");
  }
  // A signed irregularity amplitude [m] (+ = a dip, or toward the right).
  static ValidRange irregularity_amplitude() {
    return between(-0.1, 0.1,
                   "a defect beyond 100 mm derails any vehicle; the largest isolated defects of "
                   "EN 13848-5's limits are about 30 mm");
  }

  // Why `v` is not valid ("value must be finite", "value -1 out of range: expected > 0"), or
  // nothing when it is. The one wording of a range violation, for the model and the harness alike.
  std::optional<std::string> violation(double v) const;
  // The range as text for a listing: "> 0", ">= 0.25 and <= 0.5", "any finite value".
  std::string text() const;
};

// The two ranges of a magnitude, named once for every parameter table's rows.
inline constexpr ValidRange kPositive = ValidRange::positive();
inline constexpr ValidRange kNonNegative = ValidRange::non_negative();

// The shortest text that reads back as `v`, in fixed notation for decimal exponents −4 … 15 and in
// exponent notation ("1e-07") beyond: the form every message of the project prints a number in.
std::string shortest_text(double v);

}  // namespace ttdyn::parameters
