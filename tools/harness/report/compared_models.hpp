#pragma once
// The models the paper's VTM/TTM sections compare (docs/model.md §9), as keys of their tables:
// 0 = the VTM (the one-car formation, its car 1), k = car k of the 8-car TTM.
namespace ttdyn::harness::report {

inline constexpr int kVtm = 0;
inline constexpr int kTtmCars[3] = {1, 4, 8};  // leading, middle, trailing

}  // namespace ttdyn::harness::report
