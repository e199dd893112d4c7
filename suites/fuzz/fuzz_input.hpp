#pragma once
// Shared by the fuzz targets (issue 18): the readers take file paths, so each input is written to a
// scratch file first, and a reader may refuse it only the way the ttdyn command turns into exit
// code 2 (InputError, std::invalid_argument). Any other exception is a finding: it would surface as
// an "internal error", so the target aborts and the fuzzer keeps the input.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <stdexcept>
#include <string>
#include <typeinfo>

#include "tools/harness/input_error.hpp"

namespace ttdyn::fuzz {

// A per-process scratch file with the given extension (readers choose their format by it).
inline std::string scratch_file(const std::string& name) {
  const char* tmp = std::getenv("TMPDIR");
  return std::string(tmp && *tmp ? tmp : "/tmp") + "/ttdyn-fuzz-" + std::to_string(::getpid()) + "-" +
         name;
}

inline void write_bytes(const std::string& path, const std::uint8_t* data, std::size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
}

// Runs `read` and accepts a clean refusal; anything else thrown aborts with its message.
template <class Read>
void expect_read_or_refusal(Read&& read) {
  try {
    read();
  } catch (const harness::InputError&) {
  } catch (const std::invalid_argument&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz: not a clean refusal (%s): %s\n", typeid(e).name(), e.what());
    std::abort();
  }
}

}  // namespace ttdyn::fuzz
