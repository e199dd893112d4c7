// Fuzz target: a case file (TOML) through load_case (parameter sets, variants, identifiers) and
// the kind's validation (every key read, the model built, the Δt check) — what `ttdyn validate`
// does.
#include "suites/fuzz/fuzz_input.hpp"
#include "tools/harness/case/case_file.hpp"
#include "tools/harness/run/run_case.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = ttdyn::fuzz::scratch_file("case.toml");
  ttdyn::fuzz::write_bytes(path, data, size);
  ttdyn::fuzz::expect_read_or_refusal([&] {
    const auto c = ttdyn::harness::load_case(path);
    ttdyn::harness::validate_case(c);
  });
  std::remove(path.c_str());
  return 0;
}
