#include "tools/harness/io/channel_csv.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include <fmt/format.h>
// fast-cpp-csv-parser triggers a GCC 12 -Wstringop-truncation false positive in its own code.
// (clang, which builds the fuzz preset, has no such warning and would warn about the name.)
#pragma GCC diagnostic push
#if !defined(__clang__)
#pragma GCC diagnostic ignored "-Wstringop-truncation"
#endif
#include <libfccp/csv.h>
#pragma GCC diagnostic pop

#include "tools/harness/input_error.hpp"
#include "tools/harness/io/atomic_file.hpp"

namespace ttdyn::harness {
namespace {

std::vector<std::string> split_fields(const char* line) {
  std::vector<std::string> out;
  std::string cur;
  for (const char* p = line; *p; ++p) {
    if (*p == ',') {
      out.push_back(cur);
      cur.clear();
    } else if (*p != '\r') {
      cur.push_back(*p);
    }
  }
  out.push_back(cur);
  for (auto& f : out) {
    const auto b = f.find_first_not_of(" \t");
    const auto e = f.find_last_not_of(" \t");
    f = b == std::string::npos ? std::string() : f.substr(b, e - b + 1);
  }
  return out;
}

}  // namespace

void split_header(const std::string& field, std::string& name, std::string& unit) {
  const auto lb = field.find('[');
  const auto rb = field.rfind(']');
  if (lb != std::string::npos && rb != std::string::npos && rb > lb) {
    name = field.substr(0, lb);
    unit = field.substr(lb + 1, rb - lb - 1);
  } else {
    name = field;
    unit.clear();
  }
}

std::string channel_csv_text(const system::ChannelTable& table) {
  std::string s;
  for (std::size_t c = 0; c < table.channels.size(); ++c) {
    if (c) s += ',';
    s += table.channels[c].header();
  }
  s += "\n";
  const std::size_t n = table.rows();
  fmt::memory_buffer buf;
  for (std::size_t r = 0; r < n; ++r) {
    for (std::size_t c = 0; c < table.channels.size(); ++c) {
      if (c) buf.push_back(',');
      fmt::format_to(std::back_inserter(buf), "{:.10e}", table.channels[c].values[r]);
    }
    buf.push_back('\n');
  }
  s.append(buf.data(), buf.size());
  return s;
}

void write_channel_csv(const std::string& path, const system::ChannelTable& table) {
  write_file_atomically(path, channel_csv_text(table));
}

system::ChannelTable read_channel_csv(const std::string& path) {
  system::ChannelTable t;
  try {
    io::LineReader in(path);
    long line_no = 0;
    bool have_header = false;
    while (char* line = in.next_line()) {
      ++line_no;
      if (line[0] == '#' || line[0] == '\0') continue;
      auto fields = split_fields(line);
      if (!have_header) {
        for (const auto& f : fields) {
          system::Channel ch;
          split_header(f, ch.name, ch.unit);
          if (ch.name.empty()) throw InputError(fmt::format("{}:{}: empty column name", path, line_no));
          t.channels.push_back(std::move(ch));
        }
        have_header = true;
        continue;
      }
      if (fields.size() != t.channels.size())
        throw InputError(fmt::format("{}:{}: expected {} fields, found {}", path, line_no,
                                     t.channels.size(), fields.size()));
      for (std::size_t c = 0; c < fields.size(); ++c) {
        errno = 0;
        char* end = nullptr;
        const double v = std::strtod(fields[c].c_str(), &end);
        if (fields[c].empty() || *end != '\0' || errno == ERANGE)
          throw InputError(fmt::format("{}:{}: column '{}': '{}' is not a number", path, line_no,
                                       t.channels[c].header(), fields[c]));
        if (!std::isfinite(v))
          throw InputError(fmt::format("{}:{}: column '{}': value is not finite ({})", path,
                                       line_no, t.channels[c].header(), fields[c]));
        t.channels[c].values.push_back(v);
      }
    }
    if (!have_header) throw InputError(fmt::format("{}: empty file (no header line)", path));
  } catch (const io::error::base& e) {
    throw InputError(fmt::format("{}: {}", path, e.what()));
  }
  return t;
}

}  // namespace ttdyn::harness
