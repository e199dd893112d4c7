// The model's parameter tables (model/*/…_parameter_fields.hpp) against the shipped sets and the
// loaders (issue 17, "each parameter declared once"): the keys of every shipped file are exactly
// the rows of its set's table (no undeclared key, no unused row), the loader reads every row, a
// value out of a row's range is refused at that key's file:line by the harness and by the model's
// own validate(), and the cross-field checks name their keys.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>
#include <string>
#include <variant>
#include <vector>

#include <fmt/format.h>

#include "model/contact/contact_parameter_fields.hpp"
#include "model/coupling/intercar_parameter_fields.hpp"
#include "model/parameters/parameter_error.hpp"
#include "model/track/track_parameter_fields.hpp"
#include "model/vehicle/quarter_car_parameter_fields.hpp"
#include "model/vehicle/vehicle_parameter_fields.hpp"
#include "tools/harness/input_error.hpp"
#include "tools/harness/params/contact_params.hpp"
#include "tools/harness/params/field_reader.hpp"
#include "tools/harness/params/intercar_params.hpp"
#include "tools/harness/params/key_declarations.hpp"
#include "tools/harness/params/track_params.hpp"
#include "tools/harness/params/vehicle_params.hpp"

namespace parameter_tables_test {

using namespace ttdyn;
using harness::ParamTree;
using parameters::ParameterField;
using parameters::ValidRange;

const std::string params_dir = std::string(TTDYN_SOURCE_DIR) + "/reference/data/params/";

// A shipped set: its file, the case slot its loader reads, its table and its loader.
template <class S>
struct ShippedSet {
  std::string file, slot;
  const std::vector<ParameterField<S>>& rows;
  S (*load)(const ParamTree&, const std::string&);
  ParamTree tree() const { return ParamTree::from_file(params_dir + file, slot); }
};

ShippedSet<vehicle::VehicleParameters> vehicle_set() {
  return {"crh380a.toml", "vehicle", vehicle::vehicle_parameter_fields(),
          &harness::load_vehicle_parameters};
}
ShippedSet<track::TrackParameters> track_set() {
  return {"ballast-track-chn60.toml", "track_structure", track::track_parameter_fields(),
          &harness::load_track_parameters};
}
ShippedSet<contact::ContactParameters> contact_set(const std::string& file) {
  return {file, "contact", contact::contact_parameter_fields(), &harness::load_contact_parameters};
}
ShippedSet<coupling::InterCarParameters> intercar_set() {
  return {"crh380a-intercar.toml", "intercar", coupling::intercar_parameter_fields(),
          &harness::load_intercar_parameters};
}

vehicle::QuarterCarParameters load_quarter_car(const ParamTree& t, const std::string& slot) {
  return harness::read_validated(t, slot, vehicle::quarter_car_parameter_fields());
}
// The quarter car's loader is the case runner's (tools/harness/run/quarter_car_case.cpp), which is
// this one call.
ShippedSet<vehicle::QuarterCarParameters> quarter_car_set() {
  return {"quarter-car-h0.toml", "quarter_car", vehicle::quarter_car_parameter_fields(),
          &load_quarter_car};
}

// Runs `check` on each shipped set.
template <class Check>
void for_each_set(Check&& check) {
  check(vehicle_set());
  check(track_set());
  check(contact_set("contact-s1002-uic60.toml"));
  check(contact_set("contact-benchmark-manchester.toml"));
  check(intercar_set());
  check(quarter_car_set());
}

bool is_numeric(parameters::FieldKind k) {
  return k == parameters::FieldKind::number || k == parameters::FieldKind::integer ||
         k == parameters::FieldKind::numbers;
}

// Just outside the range: at an open bound, or 1 beyond a closed one.
double outside(const ValidRange& r) {
  if (r.min) return r.min_exclusive ? *r.min : *r.min - 1.0;
  return r.max_exclusive ? *r.max : *r.max + 1.0;
}

TEST(ParameterTables, EveryKeyOfAShippedSetIsARowAndEveryRowAKeyOfIt) {
  for_each_set([](const auto& set) {
    std::set<std::string> in_file, declared;
    const ParamTree tree = set.tree();
    for (const auto& [key, e] : tree.entries()) in_file.insert(key);
    for (const auto& row : set.rows) declared.insert(harness::slot_key(set.slot, row.key));
    for (const auto& k : in_file) EXPECT_TRUE(declared.count(k)) << set.file << ": undeclared " << k;
    for (const auto& k : declared) EXPECT_TRUE(in_file.count(k)) << set.file << ": unused row " << k;
    EXPECT_EQ(declared.size(), set.rows.size()) << set.file << ": a key declared twice";
  });
}

// A new shipped file needs its set here (and a table, if it is a new set).
TEST(ParameterTables, EveryShippedFileIsChecked) {
  std::set<std::string> shipped, checked;
  for (const auto& e : std::filesystem::directory_iterator(params_dir))
    if (e.path().extension() == ".toml") shipped.insert(e.path().filename().string());
  for_each_set([&](const auto& set) { checked.insert(set.file); });
  EXPECT_EQ(shipped, checked);
}

TEST(ParameterTables, TheLoaderReadsEveryRowAndTheModelAcceptsTheSet) {
  for_each_set([](const auto& set) {
    const ParamTree tree = set.tree();
    const auto loaded = set.load(tree, set.slot);
    for (const auto& row : set.rows)
      EXPECT_TRUE(tree.entries().at(harness::slot_key(set.slot, row.key)).used)
          << set.file << ": " << row.key << " not read";
    EXPECT_NO_THROW(loaded.validate()) << set.file;
  });
}

TEST(ParameterTables, EveryNumericRowStatesABoundAUnitAndADescription) {
  for_each_set([](const auto& set) {
    for (const auto& row : set.rows) {
      EXPECT_FALSE(row.description.empty()) << row.key;
      if (!is_numeric(row.kind())) continue;
      EXPECT_TRUE(row.range.min || row.range.max) << set.file << ": " << row.key << " unbounded";
      EXPECT_FALSE(row.unit.empty()) << set.file << ": " << row.key << " has no unit";
    }
  });
}

// The harness: each row's key set out of range (or, for a text, to a refused value) through the
// override mechanism at a named file:line, then loaded: the message starts at that place and key.
TEST(ParameterTables, AValueOutOfARowsRangeIsRefusedAtItsFileLineAndKey) {
  std::size_t refused = 0;
  for_each_set([&](const auto& set) {
    for (const auto& row : set.rows) {
      std::string value;
      if (is_numeric(row.kind())) {
        value = fmt::format("{}", outside(row.range));
        if (row.kind() == parameters::FieldKind::numbers) value = "[" + value + "]";
      } else if (row.kind() == parameters::FieldKind::text) {
        value = row.choices.empty() ? "\"\"" : "\"no-such-choice\"";
      } else {
        continue;  // a flag has no invalid value
      }
      ParamTree tree = set.tree();
      const std::string key = harness::slot_key(set.slot, row.key);
      tree.set(key, value, "override.toml", 7);
      try {
        (void)set.load(tree, set.slot);
        ADD_FAILURE() << set.file << ": " << key << " = " << value << " accepted";
      } catch (const harness::InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("override.toml:7: " + key + ": ", 0), 0u)
            << e.what();
        ++refused;
      }
    }
  });
  // Every row but the vehicle set's 2 flags: 59 vehicle + 34 track + 2 × 21 contact + 17 intercar
  // + 7 quarter car.
  EXPECT_EQ(refused, 159u);
}

// The model alone, as a C++ user of the library without the harness meets it: a loaded set with
// one field set out of its row's range fails validate() with that row's key.
TEST(ParameterTables, ValidateRefusesEveryFieldOutOfItsRowsRangeWithTheKey) {
  for_each_set([](const auto& set) {
    const auto good = set.load(set.tree(), set.slot);
    for (const auto& row : set.rows) {
      auto bad = good;
      bool changed = true;
      std::visit(
          [&](const auto& a) {
            using T = std::decay_t<decltype(a.get(bad))>;
            if constexpr (std::is_same_v<T, double>) a.set(bad, outside(row.range));
            else if constexpr (std::is_same_v<T, std::int64_t>)
              a.set(bad, static_cast<std::int64_t>(outside(row.range)));
            else if constexpr (std::is_same_v<T, std::vector<double>>) a.set(bad, {outside(row.range)});
            else if constexpr (std::is_same_v<T, std::string>) {
              if (row.choices.empty()) a.set(bad, "");
              else changed = false;  // a choice's field cannot hold a name outside its enum
            } else {
              changed = false;  // a flag has no invalid value
            }
          },
          row.access);
      if (!changed) continue;
      try {
        bad.validate();
        ADD_FAILURE() << set.file << ": " << row.key << " out of range accepted";
      } catch (const parameters::ParameterError& e) {
        EXPECT_EQ(e.key(), row.key) << e.what();
      }
    }
  });
}

// A cross-field check names the key it is about, at that key's line.
template <class S>
void expect_refused_at(const ShippedSet<S>& set, const std::string& key, const std::string& value,
                       const std::string& at_key) {
  ParamTree tree = set.tree();
  tree.set(harness::slot_key(set.slot, key), value, "override.toml", 3);
  try {
    (void)set.load(tree, set.slot);
    ADD_FAILURE() << key << " = " << value << " accepted";
  } catch (const harness::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(tree.where(harness::slot_key(set.slot, at_key)) + ": "),
              std::string::npos)
        << e.what();
  }
}

TEST(ParameterTables, CrossFieldChecksNameTheirKeys) {
  expect_refused_at(vehicle_set(), "geometry.half_bogie_distance", "1.0",
                    "geometry.half_bogie_distance");
  expect_refused_at(vehicle_set(), "secondary.air_spring.upper_height", "0.7",
                    "secondary.air_spring.upper_height");
  expect_refused_at(vehicle_set(), "secondary.bump_stop.force", "[1.0, 2.0]",
                    "secondary.bump_stop.force");
  expect_refused_at(track_set(), "sleeper.rail_seat_offset", "1.3", "sleeper.rail_seat_offset");
  const auto contact = contact_set("contact-s1002-uic60.toml");
  expect_refused_at(contact, "mounting.gauge", "1.3", "mounting.gauge");
  expect_refused_at(contact, "material.G_m", "7.0e10", "material.G_m");
  expect_refused_at(intercar_set(), "geometry.car_centre_spacing", "24.0",
                    "geometry.car_centre_spacing");
  expect_refused_at(intercar_set(), "coupler.pivot_inset", "13.0", "coupler.pivot_inset");
  expect_refused_at(intercar_set(), "coupler.stage_change", "0.0005", "coupler.stage_change");
}

TEST(ParameterTables, DeclarationsOfResolvedKeysForTheParamsCommand) {
  const auto* mass = harness::find_key_declaration("vehicle.carbody.mass");
  ASSERT_NE(mass, nullptr);
  EXPECT_EQ(mass->unit, "kg");
  EXPECT_EQ(mass->range, "> 0");
  const auto* model = harness::find_key_declaration("contact.material.normal_model");
  ASSERT_NE(model, nullptr);
  EXPECT_EQ(model->range, "hertz | zhai-conical | zhai-worn | kik-piotrowski");
  EXPECT_EQ(harness::find_key_declaration("run.speed_kmh"), nullptr);  // a case key, no table
}

}  // namespace parameter_tables_test
