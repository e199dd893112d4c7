#pragma once
// Named output channels of a run (docs/model.md §3): a time (or distance) column plus one column per
// channel, each with its unit. channel_recorder.hpp fills one from a solver's steps.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace ttdyn::system {

struct Channel {
  std::string name;  // dotted, self-describing: "car1.ws1.L.Q"
  std::string unit;  // "N", "m", "m/s2", ...
  std::vector<double> values;
  // CSV header form: name[unit].
  std::string header() const { return name + "[" + unit + "]"; }
};

struct ChannelTable {
  std::vector<Channel> channels;  // channels[0] is the abscissa (t[s] or s[m])

  std::size_t rows() const { return channels.empty() ? 0 : channels.front().values.size(); }
  // Index of a channel by name (without unit), or by header "name[unit]"; throws if absent.
  std::size_t index(const std::string& name_or_header) const {
    for (std::size_t i = 0; i < channels.size(); ++i)
      if (channels[i].name == name_or_header || channels[i].header() == name_or_header) return i;
    throw std::out_of_range("no channel named '" + name_or_header + "'");
  }
  bool has(const std::string& name_or_header) const {
    for (const auto& c : channels)
      if (c.name == name_or_header || c.header() == name_or_header) return true;
    return false;
  }
  const Channel& operator[](const std::string& name) const { return channels[index(name)]; }
  // The values of channel `name` on the rows whose abscissa is ≥ from (a record's evaluation part
  // after its run-in; the abscissa rises, so these are the last rows).
  std::vector<double> values_from(const std::string& name, double from) const {
    const auto& t = channels.at(0).values;
    const auto& x = (*this)[name].values;
    std::vector<double> out;
    for (std::size_t i = 0; i < t.size(); ++i)
      if (t[i] >= from) out.push_back(x[i]);
    return out;
  }
};

}  // namespace ttdyn::system
