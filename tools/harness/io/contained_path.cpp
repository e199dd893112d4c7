#include "tools/harness/io/contained_path.hpp"

#include <filesystem>

#include <fmt/format.h>

#include "tools/harness/input_error.hpp"
#include "tools/harness/io/identifier.hpp"

namespace ttdyn::harness {
namespace fs = std::filesystem;

bool is_safe_path_component(std::string_view name) { return is_safe_channel_name(name); }

std::string contained_path(const std::string& root, std::string_view name, const std::string& what) {
  if (!is_safe_path_component(name))
    throw InputError(fmt::format("{} '{}' cannot name a folder or file: use letters, digits and "
                                 "_ . + - @ (starting with a letter or digit, no '..', at most {} "
                                 "characters)",
                                 what, printable(name), max_identifier_length));
  const fs::path joined = (fs::path(root) / fs::path(std::string(name))).lexically_normal();
  // Belt and braces: the alphabet already excludes '/', so the parent is the root itself.
  const fs::path root_dir = (fs::path(root) / "x").lexically_normal().parent_path();
  if (joined.parent_path() != root_dir)
    throw InputError(fmt::format("{} '{}' leaves {}", what, printable(name), root));
  return joined.string();
}

}  // namespace ttdyn::harness
