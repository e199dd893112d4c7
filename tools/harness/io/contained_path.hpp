#pragma once
// Folders named after identifiers from files (golden/<case-id>/, reports/out/check/<case-id>/,
// <channel>.overlay.png): the name must be one safe path component, so the result is a direct
// child of the root whatever the file said.
#include <string>
#include <string_view>

namespace ttdyn::harness {

// Letters, digits and _ . + - @, starting with a letter or digit, no "..", at most
// max_identifier_length characters: a case id with its variant ("V1v-quick@equivalent") or a
// channel name.
bool is_safe_path_component(std::string_view name);

// root / name, after checking that `name` is a safe path component (else InputError naming
// `what` and the string) and that the joined path lies directly under root.
std::string contained_path(const std::string& root, std::string_view name, const std::string& what);

}  // namespace ttdyn::harness
