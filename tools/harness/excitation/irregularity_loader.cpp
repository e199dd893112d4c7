#include "tools/harness/excitation/irregularity_loader.hpp"

#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>

#include "model/excitation/local_defect.hpp"
#include "model/excitation/measured_irregularity.hpp"
#include "model/excitation/periodic_sine_irregularity.hpp"
#include "model/excitation/random_track.hpp"
#include "model/excitation/track_spectra.hpp"
#include "tools/harness/excitation/measured_irregularity_csv.hpp"
#include "tools/harness/input_error.hpp"

namespace ttdyn::harness {
namespace {

namespace ex = excitation;

ex::DefectDirection direction(const ParamTree& t, const std::string& key) {
  return t.text_or(key, "vertical", {"vertical", "lateral"}) == "vertical"
             ? ex::DefectDirection::vertical
             : ex::DefectDirection::lateral;
}

// A path relative to the file that set the key (the case file or a parameter set).
std::string resolve_path(const ParamTree& t, const std::string& key) {
  const std::string v = t.text(key);
  std::filesystem::path p(v);
  if (p.is_relative()) {
    const std::string& from = t.entries().at(key).file;
    if (!from.empty() && from.front() != '-') p = std::filesystem::path(from).parent_path() / p;
  }
  return p.lexically_normal().string();
}

}  // namespace

std::unique_ptr<ex::Irregularity> load_irregularity(const ParamTree& t, const std::string& prefix) {
  if (t.keys_under(prefix).empty()) return std::make_unique<ex::NoIrregularity>();
  const auto key = [&](const char* k) { return prefix + "." + k; };
  const std::string kind = t.text(
      key("kind"), {"none", "periodic-sine", "sine-defect", "versine-defect", "random", "measured"});
  // Model constructors validate and throw std::invalid_argument; report it at the kind key's line.
  try {
    if (kind == "none") return std::make_unique<ex::NoIrregularity>();
    if (kind == "periodic-sine") {
      const ex::HarmonicIrregularity h(t.number(key("wavelength"), Range::positive()),
                                       t.number(key("amplitude"), Range::irregularity_amplitude()));
      return std::make_unique<ex::PeriodicSineIrregularity>(h, direction(t, key("direction")));
    }
    if (kind == "sine-defect" || kind == "versine-defect") {
      ex::LocalDefectParameters p;
      p.shape = kind == "sine-defect" ? ex::DefectShape::sine : ex::DefectShape::versine;
      p.direction = direction(t, key("direction"));
      p.wavelength = t.number(key("wavelength"), Range::positive());
      p.amplitude = t.number(key("amplitude"), Range::irregularity_amplitude());
      p.start = t.number(key("start"), Range::along_line());
      return std::make_unique<ex::LocalDefect>(p);
    }
    if (kind == "random") {
      const auto spectrum = ex::make_track_spectrum(t.text(
          key("spectrum"), {ex::track_spectrum_names.begin(), ex::track_spectrum_names.end()}));
      ex::RandomTrackSettings s;
      s.seed = static_cast<std::uint64_t>(t.integer(key("seed"), Range::non_negative()));
      s.length = t.number(key("length"), Range::positive());
      s.ds = t.number_or(key("ds"), s.ds, Range::positive());
      if (t.has(key("band"))) {
        const auto band = t.numbers(key("band"), Range::positive());
        if (band.size() != 2 || !(band[0] < band[1]))
          throw InputError(fmt::format("{}: band: expected [shortest, longest] wavelength in m",
                                       t.where(key("band"))));
        s.min_wavelength = band[0];
        s.max_wavelength = band[1];
      }
      return std::make_unique<ex::RandomTrack>(*spectrum, s);
    }
    // measured
    return std::make_unique<ex::MeasuredIrregularity>(
        read_measured_irregularity_csv(resolve_path(t, key("file"))));
  } catch (const std::invalid_argument& e) {
    throw InputError(fmt::format("{}: {}", t.where(key("kind")), e.what()));
  }
}

}  // namespace ttdyn::harness
