#pragma once
// What the model's parameter tables declare about a resolved key of a case ("vehicle.carbody.mass"):
// its unit, description and valid range, for `ttdyn params`. The sets with a table, under the slots
// their loaders read: vehicle, track_structure, contact, intercar, quarter_car.
#include <string>

namespace ttdyn::harness {

struct KeyDeclaration {
  std::string unit;         // "kg"; "" for a text or a flag
  std::string description;
  std::string range;        // "> 0", ">= 0.25 and <= 0.5"; "" for a flag; the choices of a text
};

// The declaration of `key`, or null when no table declares it (a key of the case itself).
const KeyDeclaration* find_key_declaration(const std::string& key);

}  // namespace ttdyn::harness
