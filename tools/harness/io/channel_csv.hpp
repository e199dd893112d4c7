#pragma once
// Channel tables as CSV: a header of name[unit] fields, values as %.10e (docs/model.md §11).
// Reading uses fast-cpp-csv-parser's line reader; a malformed file is refused with file:line.
#include <string>

#include "model/system/channel_table.hpp"

namespace ttdyn::harness {

// Writes atomically (temporary name, then rename).
void write_channel_csv(const std::string& path, const system::ChannelTable& table);
std::string channel_csv_text(const system::ChannelTable& table);

// Reads any CSV whose header fields are name[unit] (a field without brackets has unit "").
// Lines starting with '#' are comments. Throws InputError naming file:line on a bad row
// (wrong field count, a field that is not a number, NaN).
system::ChannelTable read_channel_csv(const std::string& path);

// Splits "name[unit]" into its parts.
void split_header(const std::string& field, std::string& name, std::string& unit);

}  // namespace ttdyn::harness
