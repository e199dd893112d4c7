#pragma once
// The current time in UTC as text, for provenance lines (golden manifests, report pages).
#include <chrono>
#include <ctime>
#include <string>

namespace ttdyn::harness {

// `format` as for std::strftime; ISO 8601 ("2026-12-18T07:51:53Z") by default.
inline std::string utc_now(const char* format = "%Y-%m-%dT%H:%M:%SZ") {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[64];
  std::strftime(buf, sizeof buf, format, &tm);
  return buf;
}

// The reports' form: "2026-12-18 07:51:53 UTC".
inline std::string utc_now_readable() { return utc_now("%Y-%m-%d %H:%M:%S UTC"); }

}  // namespace ttdyn::harness
