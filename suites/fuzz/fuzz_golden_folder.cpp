// Fuzz target: a golden folder — manifest.toml and series.csv — read with its cross-checks
// (channels named in the manifest exist in the series, identifiers, row counts). The input is the
// manifest and the series separated by the first NUL byte (or the manifest alone).
#include <filesystem>
#include <fstream>

#include "suites/fuzz/fuzz_input.hpp"
#include "tools/harness/golden/golden_folder.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fs = std::filesystem;
  const fs::path dir = ttdyn::fuzz::scratch_file("golden");
  fs::create_directories(dir);
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto split = text.find('\0');
  const std::string manifest = text.substr(0, split);
  const std::string series = split == std::string::npos ? std::string() : text.substr(split + 1);
  std::ofstream(dir / "manifest.toml", std::ios::binary | std::ios::trunc) << manifest;
  std::ofstream(dir / "series.csv", std::ios::binary | std::ios::trunc) << series;
  ttdyn::fuzz::expect_read_or_refusal([&] { (void)ttdyn::harness::golden::read_golden(dir.string()); });
  fs::remove_all(dir);
  return 0;
}
