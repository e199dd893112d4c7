#pragma once
// A CLI11 validator for options that must be a finite number > 0, whose message names the value
// given (CLI::PositiveNumber's prints the whole double range instead). Shared by the subcommands.
#include <cmath>
#include <cstdlib>
#include <string>

#include <CLI/CLI.hpp>

namespace ttdyn::cli {

inline const CLI::Validator kPositiveFinite(
    [](std::string& v) -> std::string {
      char* end = nullptr;
      const double x = std::strtod(v.c_str(), &end);
      if (v.empty() || *end != '\0' || !std::isfinite(x) || !(x > 0.0))
        return "must be a finite number > 0, got '" + v + "'";
      return {};
    },
    "> 0");

}  // namespace ttdyn::cli
