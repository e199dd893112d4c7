#pragma once
// Profile file readers (docs/model.md §7.1). File I/O is the harness's job; the model gets the points.
//
// Supported formats:
//  * SIMPACK .prw (wheel) / .prr (rail): the `spline.begin … point.begin … point.end` block. The
//    processing flags are honoured in SIMPACK's numbered order: shift.y/z (2), bound.y/z (4, active
//    only when min < max), mirror.y/z (5), inversion (6), units.len.f (7, l[user]/l[m]). rotate (3) and
//    point.dist.min (1) other than 0 are refused as unsupported; approx.smooth is ignored (the model
//    interpolates, it does not smooth). Lines starting with '!' are comments (so a commented-out point
//    is skipped). A `units.len` name other than 'mm' or 'm' is an unknown unit.
//  * CSV: '#' comment lines, then a header naming the convention, then "y,z" rows. The header has
//    two columns, `y_out[U]` or `y_in[U]` (lateral toward the field side / toward the track centre)
//    and `z_down[U]` or `z_up[U]`, with U one of mm, m. Example:  y_out[mm],z_down[mm]
//
// The result is in the side-local profile frame of model/contact/profile.hpp (y toward the field
// side, z down, metres). Bad files are refused with InputError "file:line: what": fewer than 10
// points (or more than 20000), a coordinate that is not a finite number, a repeated point, a list
// that reverses along its arc, a curve that crosses or touches itself, an unknown unit.
// Near-vertical runs are accepted.
#include <string>
#include <vector>

#include "model/contact/profile.hpp"

namespace ttdyn::harness {

struct ProfileFile {
  std::string path;
  std::vector<contact::ProfilePoint> points;  // [m], side-local profile frame
  int simpack_type = -1;  // SIMPACK header type: 0 rail, 1 wheel; -1 for CSV
  std::string comment;    // SIMPACK `comment` or empty
};

// Chooses the reader by extension (.prw, .prr, .csv).
ProfileFile read_profile_file(const std::string& path);
ProfileFile read_simpack_profile(const std::string& path);
ProfileFile read_csv_profile(const std::string& path);

// Reads and builds the model's profile in one step.
contact::Profile load_profile(const std::string& path);

}  // namespace ttdyn::harness
