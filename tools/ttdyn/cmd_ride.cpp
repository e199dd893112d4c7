// ttdyn ride --in series.csv [--from S] [--segment S] [--sperling-window S] [--json] — the ride
// quantities per car of a run's recorded series (tools/harness/study/ride_sensitivity.hpp): the
// car-body floor accelerations' band power 0.5–4 Hz and Sperling index, lateral and vertical.
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "tools/harness/input_error.hpp"
#include "tools/harness/io/channel_csv.hpp"
#include "tools/harness/study/ride_sensitivity.hpp"
#include "tools/ttdyn/command_registry.hpp"

namespace ttdyn::cli::cmd_ride {

struct Options {
  std::string in;
  ttdyn::harness::study::RideOptions ride;
  bool json = false;
};

int run(const Options& o) {
  std::vector<ttdyn::harness::study::RideQuantities> cars;
  try {
    cars = ttdyn::harness::study::ride_quantities(ttdyn::harness::read_channel_csv(o.in), o.ride);
  } catch (const ttdyn::harness::InputError& e) {
    if (std::string(e.what()).rfind(o.in, 0) == 0) throw;  // the reader named the file already
    throw ttdyn::harness::InputError(o.in + ": " + e.what());
  }
  if (o.json) {
    std::cout << "[";
    for (std::size_t i = 0; i < cars.size(); ++i)
      std::cout << fmt::format(
          "{}{{\"car\": {}, \"lateral_band_power\": {:.6e}, \"vertical_band_power\": {:.6e}, "
          "\"lateral_sperling\": {:.4f}, \"vertical_sperling\": {:.4f}}}",
          i ? ", " : "", cars[i].car, cars[i].lateral_band_power, cars[i].vertical_band_power,
          cars[i].lateral_sperling, cars[i].vertical_sperling);
    std::cout << "]\n";
    return ttdyn::cli::exit_ok;
  }
  std::cout << fmt::format(
      "ride quantities of {} from t = {} s (band {}–{} Hz, Welch {} s; Sperling {} s windows)\n",
      o.in, o.ride.from_s, o.ride.band_lo_hz, o.ride.band_hi_hz, o.ride.segment_s,
      o.ride.sperling_window_s);
  std::cout << "car  P_lat [(m/s2)^2]  P_vert [(m/s2)^2]  W_lat  W_vert\n";
  for (const auto& q : cars)
    std::cout << fmt::format("{:3d}  {:16.4e}  {:17.4e}  {:5.2f}  {:6.2f}\n", q.car,
                             q.lateral_band_power, q.vertical_band_power, q.lateral_sperling,
                             q.vertical_sperling);
  return ttdyn::cli::exit_ok;
}

const bool registered = ttdyn::cli::register_command(
    "ride", "Ride quantities per car (floor-acceleration band power 0.5–4 Hz, Sperling) of a series",
    [](CLI::App& sub) -> ttdyn::cli::Runner {
      auto o = std::make_shared<Options>();
      sub.add_option("--in", o->in, "series.csv of a run folder")->required();
      sub.add_option("--from", o->ride.from_s, "start of the evaluated record [s]")
          ->capture_default_str()
          ->check(CLI::NonNegativeNumber);
      sub.add_option("--segment", o->ride.segment_s, "Welch segment for the band power [s]")
          ->capture_default_str()
          ->check(CLI::PositiveNumber);
      sub.add_option("--sperling-window", o->ride.sperling_window_s, "Sperling window [s]")
          ->capture_default_str()
          ->check(CLI::PositiveNumber);
      sub.add_flag("--json", o->json, "machine-readable output");
      return [o]() -> int { return run(*o); };
    });

}  // namespace ttdyn::cli::cmd_ride
