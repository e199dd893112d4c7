#include "tools/harness/excitation/random_track_csv.hpp"

#include <cmath>

#include <fmt/format.h>

#include "model/system/channel_table.hpp"
#include "tools/harness/io/channel_csv.hpp"

namespace ttdyn::harness {

namespace ex = excitation;

std::string random_track_csv_text(const ex::RandomTrack& track, const std::string& spectrum_name,
                                  ComponentSamples* samples) {
  const auto& st = track.settings();
  const auto rows = static_cast<std::size_t>(std::floor(st.length / st.ds + 1e-9)) + 1;
  system::ChannelTable t;
  t.channels.push_back({"s", "m", {}});
  for (const char* r : {"left_vertical", "right_vertical", "left_lateral", "right_lateral"})
    t.channels.push_back({r, "m", {}});
  for (ex::Component c : ex::all_components) t.channels.push_back({ex::component_name(c), "m", {}});
  for (auto& c : t.channels) c.values.reserve(rows);
  for (std::size_t j = 0; j < rows; ++j) {
    const std::size_t k = j % track.table_size();  // only s = length = period wraps (to s = 0)
    const auto& n = track.table().nodes()[k];
    const double row[9] = {static_cast<double>(j) * st.ds, n.z_left, n.z_right, n.y_left, n.y_right,
                           track.samples(ex::Component::vertical_profile)[k],
                           track.samples(ex::Component::alignment)[k],
                           track.samples(ex::Component::cross_level)[k],
                           track.samples(ex::Component::gauge)[k]};
    for (std::size_t c = 0; c < 9; ++c) t.channels[c].values.push_back(row[c]);
  }
  if (samples) {
    samples->ds = st.ds;
    for (std::size_t c = 0; c < 4; ++c) samples->x[c] = t.channels[5 + c].values;
  }
  const bool german = spectrum_name.rfind("german", 0) == 0;
  const std::string header = fmt::format(
      "# ttdyn irregularity: spectrum {}, seed {}, band {:g}–{:g} m, ds {:g} m, length {:g} m "
      "(period {:g} m)\n"
      "# z down: vertical + = dip; y right: lateral + = right. cross_level = z_R − z_L (+ = left "
      "rail high){}; gauge = y_R − y_L (+ = wider)\n"
      "# rails: z_L/R = vertical_profile ∓ cross_level/2, y_L/R = alignment ∓ gauge/2 (docs/model.md §8)\n",
      spectrum_name, st.seed, st.min_wavelength, st.max_wavelength, st.ds, st.length, track.period(),
      german ? ", = 2b·θ_c with b = 0.75 m of the German cross-level angle θ_c" : "");
  return header + channel_csv_text(t);
}

}  // namespace ttdyn::harness
