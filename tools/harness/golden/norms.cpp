#include "tools/harness/golden/norms.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

namespace ttdyn::harness::golden {
namespace {

constexpr Norm all_norms[] = {Norm::max_abs, Norm::max_rel,     Norm::rms,
                              Norm::rms_rel, Norm::correlation, Norm::band_db};

// "%.4g"-like, but NaN and infinities spelled out so messages stay readable.
std::string num(double v) { return fmt::format("{:.6g}", v); }

std::string label(const CheckResult& r) {
  return fmt::format("{}: {} {}[{}]", r.case_id, r.is_metric ? "metric" : "channel", r.channel,
                     r.unit);
}

long argmax_abs_diff(const std::vector<double>& g, const std::vector<double>& n) {
  long worst = -1;
  double best = -1.0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    const double d = std::abs(n[i] - g[i]);
    if (d > best) {
      best = d;
      worst = static_cast<long>(i);
    }
  }
  return worst;
}

void set_worst(CheckResult& r, long i, const std::vector<double>& x, const std::vector<double>& g,
               const std::vector<double>& n) {
  r.worst_index = i;
  if (i < 0) return;
  const auto k = static_cast<std::size_t>(i);
  if (k < x.size()) r.abscissa = x[k];
  if (k < g.size()) r.golden_value = g[k];
  if (k < n.size()) r.new_value = n[k];
}

std::string worst_text(const CheckResult& r) {
  if (r.worst_index < 0) return {};
  return fmt::format("; worst sample {} at {} = {}: golden = {}, new = {}, diff = {}",
                     r.worst_index, r.abscissa_name, num(r.abscissa), num(r.golden_value),
                     num(r.new_value), num(r.new_value - r.golden_value));
}

void verdict(CheckResult& r, const std::string& extra = {}) {
  r.pass = std::isfinite(r.value) && r.value <= r.tolerance;
  r.message = fmt::format("{}: {} = {} {} tolerance {}{}{}", label(r), r.norm, num(r.value),
                          r.pass ? "<=" : ">", num(r.tolerance), worst_text(r), extra);
  if (!r.pass) r.message = "FAIL " + r.message;
}

void fail(CheckResult& r, const std::string& why) {
  r.pass = false;
  r.message = fmt::format("FAIL {}: {}: {}{}", label(r), r.norm, why, worst_text(r));
}

// Fails r when the samples cannot be compared: different lengths, none, or a value that is not
// finite (the first such sample named). Returns whether it failed.
bool refuse_unusable_samples(const std::vector<double>& x, const std::vector<double>& g,
                             const std::vector<double>& n, CheckResult& r) {
  if (g.size() != n.size()) {
    fail(r, fmt::format("length mismatch: golden has {} samples, new has {}", g.size(), n.size()));
    return true;
  }
  if (g.empty()) {
    fail(r, "no samples");
    return true;
  }
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!std::isfinite(n[i]) || !std::isfinite(g[i])) {
      set_worst(r, static_cast<long>(i), x, g, n);
      fail(r, fmt::format("{} value is not finite at sample {}",
                          std::isfinite(n[i]) ? "golden" : "new", i));
      return true;
    }
  }
  return false;
}

// What several norms share: the golden peak |g|, the RMS of the difference and of the golden, and
// the sample of the largest |n − g|.
struct SampleSummary {
  double peak_g = 0.0, rms_d = 0.0, rms_g = 0.0;
  long worst = -1;
};

SampleSummary summarize(const std::vector<double>& g, const std::vector<double>& n) {
  const std::size_t N = g.size();
  double peak_g = 0.0, sum_d2 = 0.0, sum_g2 = 0.0;
  for (std::size_t i = 0; i < N; ++i) {
    const double d = n[i] - g[i];
    peak_g = std::max(peak_g, std::abs(g[i]));
    sum_d2 += d * d;
    sum_g2 += g[i] * g[i];
  }
  SampleSummary s;
  s.peak_g = peak_g;
  s.rms_d = std::sqrt(sum_d2 / static_cast<double>(N));
  s.rms_g = std::sqrt(sum_g2 / static_cast<double>(N));
  s.worst = argmax_abs_diff(g, n);
  return s;
}

void max_rel(const ChannelTolerance& tol, const std::vector<double>& x,
             const std::vector<double>& g, const std::vector<double>& n, const SampleSummary& sum,
             CheckResult& r) {
  const std::size_t N = g.size();
  const double floor = tol.significant * sum.peak_g;
  double best = 0.0;
  long at = -1;
  std::size_t used = 0;
  for (std::size_t i = 0; i < N; ++i) {
    if (std::abs(g[i]) < floor || g[i] == 0.0) continue;
    ++used;
    const double e = std::abs(n[i] - g[i]) / std::abs(g[i]);
    if (at < 0 || e > best) {
      best = e;
      at = static_cast<long>(i);
    }
  }
  if (used == 0) {
    // An all-zero golden has no significant range: only an exact zero passes.
    set_worst(r, sum.worst, x, g, n);
    r.value = sum.rms_d == 0.0 ? 0.0 : std::numeric_limits<double>::infinity();
    verdict(r, " (golden is zero everywhere: no significant range)");
  } else {
    set_worst(r, at, x, g, n);
    r.value = best;
    verdict(r, fmt::format(" (significant range: |golden| >= {} of its peak {}, {} of {} "
                           "samples)", num(tol.significant), num(sum.peak_g), used, N));
  }
}

void rms_rel(const std::vector<double>& x, const std::vector<double>& g,
             const std::vector<double>& n, const SampleSummary& sum, CheckResult& r) {
  set_worst(r, sum.worst, x, g, n);
  if (sum.rms_g == 0.0) {
    r.value = sum.rms_d == 0.0 ? 0.0 : std::numeric_limits<double>::infinity();
    verdict(r, " (golden RMS is zero)");
  } else {
    r.value = sum.rms_d / sum.rms_g;
    verdict(r, fmt::format(" (RMS golden = {}, RMS diff = {})", num(sum.rms_g), num(sum.rms_d)));
  }
}

void correlation(const std::vector<double>& x, const std::vector<double>& g,
                 const std::vector<double>& n, const SampleSummary& sum, CheckResult& r) {
  set_worst(r, sum.worst, x, g, n);
  if (sum.rms_d == 0.0) {
    r.value = 0.0;
    verdict(r);
    return;
  }
  const std::size_t N = g.size();
  double mg = 0.0, mn = 0.0;
  for (std::size_t i = 0; i < N; ++i) {
    mg += g[i];
    mn += n[i];
  }
  mg /= static_cast<double>(N);
  mn /= static_cast<double>(N);
  double sgg = 0.0, snn = 0.0, sgn = 0.0;
  for (std::size_t i = 0; i < N; ++i) {
    sgg += (g[i] - mg) * (g[i] - mg);
    snn += (n[i] - mn) * (n[i] - mn);
    sgn += (g[i] - mg) * (n[i] - mn);
  }
  if (sgg == 0.0 || snn == 0.0) {
    r.value = std::numeric_limits<double>::infinity();
    fail(r, "correlation undefined: a constant signal differs from the other");
    return;
  }
  r.value = 1.0 - sgn / std::sqrt(sgg * snn);
  verdict(r);
}

// Band power: Σ value over samples with lo ≤ x < hi; also returns the first index in the band.
double band_power(const std::vector<double>& x, const std::vector<double>& v, double lo, double hi,
                  long& first, long& count) {
  double p = 0.0;
  first = -1;
  count = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (x[i] >= lo && x[i] < hi) {
      if (first < 0) first = static_cast<long>(i);
      ++count;
      p += v[i];
    }
  }
  return p;
}

void band_db(const ChannelTolerance& tol, const std::vector<double>& x,
             const std::vector<double>& g, const std::vector<double>& n, CheckResult& r) {
  if (tol.bands.empty()) return fail(r, "no bands stated in the manifest");
  double worst = -1.0;
  std::string worst_band;
  for (const auto& [lo, hi] : tol.bands) {
    long first = -1, count = 0, first_n = -1, count_n = 0;
    const double pg = band_power(x, g, lo, hi, first, count);
    const double pn = band_power(x, n, lo, hi, first_n, count_n);
    if (count == 0) return fail(r, fmt::format("band [{}, {}) holds no samples", num(lo), num(hi)));
    double db;
    if (pg == pn) db = 0.0;
    else if (pg <= 0.0 || pn <= 0.0) db = std::numeric_limits<double>::infinity();
    else db = std::abs(10.0 * std::log10(pn / pg));
    if (db > worst) {
      worst = db;
      r.worst_index = first;
      r.abscissa = (lo > 0.0 && hi > 0.0) ? std::sqrt(lo * hi) : 0.5 * (lo + hi);
      r.golden_value = pg;
      r.new_value = pn;
      worst_band = fmt::format(" (band [{}, {}), band powers: golden = {}, new = {})", num(lo),
                               num(hi), num(pg), num(pn));
    }
  }
  r.value = worst;
  const long keep = r.worst_index;
  r.worst_index = -1;  // the band, not one sample, is what the message should name
  verdict(r, worst_band);
  r.worst_index = keep;
}

}  // namespace

std::string_view norm_name(Norm n) {
  switch (n) {
    case Norm::max_abs: return "max-abs";
    case Norm::max_rel: return "max-rel";
    case Norm::rms: return "rms";
    case Norm::rms_rel: return "rms-rel";
    case Norm::correlation: return "correlation";
    case Norm::band_db: return "band-db";
  }
  return "?";
}

std::optional<Norm> parse_norm(std::string_view text) {
  for (Norm n : all_norms)
    if (norm_name(n) == text) return n;
  return std::nullopt;
}

std::string norm_names() {
  std::string s;
  for (Norm n : all_norms) {
    if (!s.empty()) s += ", ";
    s += norm_name(n);
  }
  return s;
}

CheckResult compare_channel(const ChannelTolerance& tol, const std::string& case_id,
                            const std::string& unit, const std::string& abscissa_name,
                            const std::vector<double>& x, const std::vector<double>& g,
                            const std::vector<double>& n) {
  CheckResult r;
  r.case_id = case_id;
  r.channel = tol.channel;
  r.unit = unit;
  r.norm = std::string(norm_name(tol.norm));
  r.tolerance = tol.tolerance;
  r.abscissa_name = abscissa_name;
  if (refuse_unusable_samples(x, g, n, r)) return r;

  const SampleSummary sum = summarize(g, n);
  switch (tol.norm) {
    case Norm::max_abs:
      set_worst(r, sum.worst, x, g, n);
      r.value = std::abs(n[static_cast<std::size_t>(sum.worst)] -
                         g[static_cast<std::size_t>(sum.worst)]);
      verdict(r);
      break;
    case Norm::max_rel:
      max_rel(tol, x, g, n, sum, r);
      break;
    case Norm::rms:
      set_worst(r, sum.worst, x, g, n);
      r.value = sum.rms_d;
      verdict(r);
      break;
    case Norm::rms_rel:
      rms_rel(x, g, n, sum, r);
      break;
    case Norm::correlation:
      correlation(x, g, n, sum, r);
      break;
    case Norm::band_db:
      band_db(tol, x, g, n, r);
      break;
  }
  return r;
}

CheckResult compare_metric(const MetricTolerance& tol, const std::string& case_id,
                           const std::string& unit, double g, double n) {
  CheckResult r;
  r.case_id = case_id;
  r.channel = tol.name;
  r.unit = unit;
  r.norm = "abs+rel";
  r.is_metric = true;
  r.golden_value = g;
  r.new_value = n;
  r.tolerance = tol.abs + tol.rel * std::abs(g);
  if (!std::isfinite(n) || !std::isfinite(g)) {
    fail(r, fmt::format("{} value is not finite (golden = {}, new = {})",
                        std::isfinite(n) ? "golden" : "new", num(g), num(n)));
    return r;
  }
  r.value = std::abs(n - g);
  r.pass = r.value <= r.tolerance;
  r.message = fmt::format("{}{}: |new - golden| = {} {} tolerance {} (abs {} + rel {} x |golden|);"
                          " golden = {}, new = {}",
                          r.pass ? "" : "FAIL ", label(r), num(r.value), r.pass ? "<=" : ">",
                          num(r.tolerance), num(tol.abs), num(tol.rel), num(g), num(n));
  return r;
}

CheckResult missing_result(const std::string& case_id, const std::string& name,
                           const std::string& unit, bool is_metric) {
  CheckResult r;
  r.case_id = case_id;
  r.channel = name;
  r.unit = unit;
  r.is_metric = is_metric;
  r.norm = "present";
  fail(r, "missing from the new run (the golden folder has it)");
  return r;
}

}  // namespace ttdyn::harness::golden
