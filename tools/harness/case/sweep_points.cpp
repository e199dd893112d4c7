#include "tools/harness/case/sweep_points.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "tools/harness/input_error.hpp"

namespace ttdyn::harness {

std::vector<std::string> SweepPoint::assignments() const {
  std::vector<std::string> out{fmt::format("run.speed_kmh={}", speed_kmh)};
  if (cars > 0) out.push_back(fmt::format("formation.cars={}", cars));
  return out;
}

namespace {

template <class T>
void refuse_repeats(const ParamTree& t, const std::string& key, const std::vector<T>& v) {
  for (std::size_t i = 0; i < v.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (v[i] == v[j])
        throw InputError(fmt::format("{}: entry {} repeats entry {} ({}): every point must differ",
                                     t.where(key), i + 1, j + 1, v[i]));
}

}  // namespace

std::vector<SweepPoint> sweep_points(const ParamTree& t) {
  if (!t.has("sweep.speeds_kmh")) {
    for (const auto& [key, entry] : t.entries())
      if (key.rfind("sweep.", 0) == 0)
        throw InputError(fmt::format("{}: a [sweep] needs speeds_kmh = [...]", t.where(key)));
    return {};
  }
  for (const auto& [key, entry] : t.entries())
    if (key.rfind("sweep.", 0) == 0 && key != "sweep.speeds_kmh" && key != "sweep.cars")
      throw InputError(fmt::format("{}: unknown key of [sweep] (expected speeds_kmh, cars)",
                                   t.where(key)));
  const auto speeds = t.numbers("sweep.speeds_kmh", Range::positive());
  if (speeds.empty())
    throw InputError(fmt::format("{}: a sweep with no points (speeds_kmh is empty)",
                                 t.where("sweep.speeds_kmh")));
  refuse_repeats(t, "sweep.speeds_kmh", speeds);
  std::vector<int> cars{0};
  if (t.has("sweep.cars")) {
    if (!t.has("formation.cars"))
      throw InputError(fmt::format("{}: sweep.cars needs the case's own [formation] cars = N",
                                   t.where("sweep.cars")));
    cars.clear();
    for (double c : t.numbers("sweep.cars", Range::between(1, 64, "a formation of 1 to 64 cars")))
      if (c != std::floor(c))
        throw InputError(fmt::format("{}: {} is not a whole number of cars", t.where("sweep.cars"), c));
      else
        cars.push_back(static_cast<int>(c));
    if (cars.empty())
      throw InputError(fmt::format("{}: a sweep with no points (cars is empty)", t.where("sweep.cars")));
    refuse_repeats(t, "sweep.cars", cars);
  }
  std::vector<SweepPoint> out;
  for (int n : cars)
    for (double v : speeds) {
      SweepPoint p;
      p.speed_kmh = v;
      p.cars = n;
      p.name = n > 0 ? fmt::format("v{}-c{}", v, n) : fmt::format("v{}", v);
      out.push_back(p);
    }
  return out;
}

}  // namespace ttdyn::harness
