// Fuzz target: a wheel or rail profile, read and built into the model's profile (arc-length
// parametrization, monotonicity, units). The same bytes go through both readers, the SIMPACK one
// (.prw/.prr share it) and the CSV one, so the repository's profile files seed the corpus as they
// are.
#include "suites/fuzz/fuzz_input.hpp"
#include "tools/harness/profiles/profile_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  for (const char* name : {"profile.prr", "profile.csv"}) {
    const std::string path = ttdyn::fuzz::scratch_file(name);
    ttdyn::fuzz::write_bytes(path, data, size);
    ttdyn::fuzz::expect_read_or_refusal([&] { (void)ttdyn::harness::load_profile(path); });
    std::remove(path.c_str());
  }
  return 0;
}
