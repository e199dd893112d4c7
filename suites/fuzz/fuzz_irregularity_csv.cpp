// Fuzz target: a measured irregularity file (CSV: s and the four rail columns, with units) read
// and turned into the model's sampled irregularity.
#include "model/excitation/measured_irregularity.hpp"
#include "suites/fuzz/fuzz_input.hpp"
#include "tools/harness/excitation/measured_irregularity_csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = ttdyn::fuzz::scratch_file("irregularity.csv");
  ttdyn::fuzz::write_bytes(path, data, size);
  ttdyn::fuzz::expect_read_or_refusal(
      [&] { (void)ttdyn::harness::read_measured_irregularity_csv(path); });
  std::remove(path.c_str());
  return 0;
}
