#pragma once
// Named output channels of a run (docs/model.md §3): a time (or distance) column plus one column per
// channel, each with its unit. The recorder decimates the solver's steps to the case's output
// rate and never allocates inside the time loop once reserve() has been called.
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
};

// Collects rows at a fixed decimation of the solver's step.
class ChannelRecorder {
 public:
  // `every` = number of solver steps per recorded row (>= 1).
  explicit ChannelRecorder(long every = 1) : every_(every < 1 ? 1 : every) {}

  std::size_t add(std::string name, std::string unit) {
    table_.channels.push_back(Channel{std::move(name), std::move(unit), {}});
    return table_.channels.size() - 1;
  }
  void reserve(std::size_t rows) {
    for (auto& c : table_.channels) c.values.reserve(rows);
  }
  bool due(long step) const { return step % every_ == 0; }
  // Appends one row; `row` has one value per channel in add() order.
  template <class Row>
  void push(const Row& row) {
    for (std::size_t i = 0; i < table_.channels.size(); ++i)
      table_.channels[i].values.push_back(row[i]);
  }
  long every() const { return every_; }
  const ChannelTable& table() const { return table_; }
  ChannelTable& table() { return table_; }

 private:
  long every_;
  ChannelTable table_;
};

}  // namespace ttdyn::system
