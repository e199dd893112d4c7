#pragma once
// The resolved parameter tree of a case: every leaf of the case file and of the parameter sets it
// names, flattened to dotted key paths ("vehicle.carbody.mass", "line.segment.1.radius"), each with
// the file and line it came from and the provenance of its set. `ttdyn params` prints it; --set and
// --scale edit it; typed loaders read from it with range checks and mark what they used, so a key
// nobody reads is reported as unknown.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <toml.hpp>

#include "model/parameters/valid_range.hpp"

namespace ttdyn::harness {

struct ParamEntry {
  toml::value value;        // a leaf: number, integer, boolean, string, or array of leaves
  std::string file;         // where the value was set (a file path, or "--set"/"--scale")
  long line = 0;            // line in that file (0 when not from a file)
  std::string provenance;   // the [meta].source of the parameter set, if any
  mutable bool used = false;
};

// The valid range of a numeric read: the model's type (model/parameters/valid_range.hpp), so that
// a row of a model's parameter table and a harness key are checked and reported alike.
using Range = parameters::ValidRange;

class ParamTree {
 public:
  // Reads a TOML file and flattens it under `prefix` (no trailing dot; "" for none). Tables named
  // "meta" at the top level are not parameters: meta.source becomes the provenance of every leaf.
  // Throws InputError with file:line on a syntax error or a duplicate key.
  static ParamTree from_file(const std::string& path, const std::string& prefix = "");
  static ParamTree from_string(const std::string& text, const std::string& name,
                               const std::string& prefix = "");

  // Adds every entry of `other`. Keys already present are an error unless `override_existing`,
  // in which case they must already exist (an override of an unknown key is an error).
  void merge(const ParamTree& other, bool override_existing);

  // Adds one entry; a key already present is a duplicate (InputError naming both places).
  void insert(const std::string& key, const ParamEntry& entry);

  bool has(const std::string& key) const { return entries_.count(key) != 0; }
  // Keys under a prefix ("line.segment" → "line.segment.0.kind", ...), sorted.
  std::vector<std::string> keys_under(const std::string& prefix) const;
  // Number of array-of-table elements under prefix ("line.segment" → 3 when .0 .1 .2 exist).
  std::size_t count_elements(const std::string& prefix) const;

  // Typed reads. Each marks the key used; a missing key, wrong type or out-of-range value throws
  // InputError naming file:line and the key.
  // Every numeric read states the key's valid range (a range is part of the key's declaration).
  double number(const std::string& key, Range r) const;
  double number_or(const std::string& key, double fallback, Range r) const;
  std::int64_t integer(const std::string& key, Range r) const;
  std::int64_t integer_or(const std::string& key, std::int64_t fallback, Range r) const;
  bool flag(const std::string& key) const;
  bool flag_or(const std::string& key, bool fallback) const;
  std::string text(const std::string& key, const std::vector<std::string>& choices = {}) const;
  std::string text_or(const std::string& key, const std::string& fallback,
                      const std::vector<std::string>& choices = {}) const;
  std::vector<double> numbers(const std::string& key, Range r) const;
  std::vector<std::string> texts(const std::string& key) const;

  // --set key=value: value is parsed as a TOML value (bare words become strings); the key must
  // exist and the new value must have the same kind (number/integer interchangeable).
  // `file`/`line` record where the new value comes from (a case variant's line, or "--set").
  void set(const std::string& key, const std::string& value_text,
           const std::string& file = "--set", long line = 0);
  // --scale key=factor: multiplies a numeric leaf (or each element of a numeric array).
  void scale(const std::string& key, double factor);

  // Throws InputError listing every key that no loader read ("unknown key").
  void require_all_used() const;

  const std::map<std::string, ParamEntry>& entries() const { return entries_; }
  // "file:line" of a key, for messages of later checks.
  std::string where(const std::string& key) const;

  // A stable text of all keys and values (for hashing the resolved parameters).
  std::string canonical_text() const;

 private:
  const ParamEntry& at(const std::string& key) const;
  std::string missing_key_message(const std::string& key) const;
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  void check_range(const std::string& key, double v, const Range& r) const;

  std::map<std::string, ParamEntry> entries_;
  std::string origin_;  // the first file read into the tree (the case file): named for missing keys
};

// Parses "key=value" (the --set / --scale argument syntax).
std::pair<std::string, std::string> split_assignment(const std::string& arg);

}  // namespace ttdyn::harness
