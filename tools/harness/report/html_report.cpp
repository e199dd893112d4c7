#include "tools/harness/report/html_report.hpp"

#include <algorithm>
#include <filesystem>

#include <fmt/format.h>

#include "tools/harness/io/atomic_file.hpp"
#include "tools/harness/io/text_quoting.hpp"

namespace ttdyn::harness::report {
namespace fs = std::filesystem;
namespace {

const char* style = R"(<style>
body { font-family: sans-serif; margin: 2em; color: #222; }
table { border-collapse: collapse; margin: 1em 0; }
th, td { border: 1px solid #bbb; padding: 0.25em 0.6em; text-align: left; vertical-align: top; }
th { background: #eee; }
td.num { text-align: right; font-family: monospace; }
.pass { color: #060; font-weight: bold; }
.fail { color: #b00; font-weight: bold; }
.msg { font-family: monospace; font-size: 0.85em; }
figure { display: inline-block; margin: 0.5em; max-width: 48%; vertical-align: top; }
figure img { max-width: 100%; border: 1px solid #ccc; }
tr.failing td { background: #fdecec; }
details { margin: 0.4em 0; }
details > summary { cursor: pointer; font-weight: bold; }
.contents { font-size: 0.9em; }
</style>
)";

std::string relative_to(const std::string& path, const std::string& out_dir) {
  if (path.empty()) return path;
  const fs::path p = fs::absolute(path).lexically_normal();
  const fs::path base = fs::absolute(out_dir).lexically_normal();
  const fs::path rel = p.lexically_relative(base);
  return rel.empty() ? p.generic_string() : rel.generic_string();
}

std::string num(double v) { return fmt::format("{:.4g}", v); }

std::string verdict(bool ok, const char* yes, const char* no) {
  return fmt::format("<span class=\"{}\">{}</span>", ok ? "pass" : "fail", ok ? yes : no);
}

std::string e(const std::string& s) { return html_escaped(s); }

std::string checks_count(std::size_t n) { return fmt::format("{} check{}", n, n == 1 ? "" : "s"); }

std::string run_time(double s) { return s < 0.0 ? "—" : fmt::format("{:.2f} s", s); }

std::string claims_title(const ClaimsTable& t) { return t.title.empty() ? "Paper claims" : t.title; }

bool has_summary_row(const std::vector<CaseSummary>& summary, const std::string& group) {
  return std::any_of(summary.begin(), summary.end(),
                     [&](const CaseSummary& s) { return s.group == group; });
}

// The figures under "Figures": those of no case (or of a case the summary does not list, so that
// none is lost).
std::vector<const FigureRef*> page_figures(const Report& r,
                                           const std::vector<CaseSummary>& summary) {
  std::vector<const FigureRef*> out;
  for (const auto& f : r.figures)
    if (f.group.empty() || !has_summary_row(summary, f.group)) out.push_back(&f);
  return out;
}

std::string figure_html(const FigureRef& f, const std::string& out_dir) {
  const std::string png = relative_to(f.png, out_dir);
  const std::string svg = relative_to(f.svg, out_dir);
  std::string h = "<figure>\n";
  h += fmt::format("<img src=\"{}\" alt=\"{}\">\n", e(png), e(f.title));
  h += fmt::format("<figcaption>{}{}{}</figcaption>\n", e(f.title),
                   f.caption.empty() ? "" : " — " + e(f.caption),
                   svg.empty() ? "" : fmt::format(" (<a href=\"{}\">svg</a>)", e(svg)));
  return h + "</figure>\n";
}

// A line of links to the page's parts, so the first screen says what lies below it.
std::string contents_html(const Report& r, const std::vector<CaseSummary>& summary) {
  std::vector<std::string> links;
  const auto add = [&links](const std::string& id, const std::string& text) {
    links.push_back(fmt::format("<a href=\"#{}\">{}</a>", id, e(text)));
  };
  if (!summary.empty()) add("summary", "Summary");
  if (!page_figures(r, summary).empty()) add("figures", "Figures");
  for (std::size_t i = 0; i < r.claims.size(); ++i)
    add(fmt::format("claims-{}", i), claims_title(r.claims[i]));
  for (std::size_t i = 0; i < r.sections.size(); ++i)
    add(fmt::format("section-{}", i), r.sections[i].title);
  for (std::size_t i = 0; i < r.tables.size(); ++i)
    add(fmt::format("table-{}", i), r.tables[i].title);
  if (!summary.empty()) add("checks", "Checks per case");
  if (!r.notes.empty()) add("notes", "Notes");
  if (links.size() < 2) return {};
  std::string h = "<p class=\"contents\">Contents: ";
  for (std::size_t i = 0; i < links.size(); ++i) h += (i ? " · " : "") + links[i];
  return h + "</p>\n";
}

// One row per case, failing cases first; each names its block of check rows further down.
std::string summary_html(const Report& r, const std::vector<CaseSummary>& summary) {
  if (summary.empty()) return {};  // a page of results without checks (`ttdyn paper`)
  const std::size_t failed = r.failures();
  const auto failing = static_cast<std::size_t>(std::count_if(
      summary.begin(), summary.end(), [](const CaseSummary& s) { return s.failing(); }));
  double run_s = 0.0;
  for (const auto& run : r.runs) run_s += run.wall_s;
  std::string h = fmt::format(
      "<h2 id=\"summary\">Summary</h2>\n<p>{} checks, {} passed, {} failed: {}</p>\n"
      "<p>{} cases and check groups, {}; the cases ran for {} in all.</p>\n",
      r.checks.size(), r.checks.size() - failed, failed,
      verdict(failed == 0, "ALL PASS", "FAILURES"), summary.size(),
      failing == 0 ? std::string("none failing") : fmt::format("{} failing (listed first)", failing),
      run_time(run_s));
  h += "<table class=\"summary\">\n<tr><th>case</th><th>checks</th><th>passed</th>"
       "<th>failed</th><th>run time</th><th>result</th></tr>\n";
  for (std::size_t i = 0; i < summary.size(); ++i) {
    const CaseSummary& s = summary[i];
    h += fmt::format("<tr{}><td><a href=\"#checks-{}\">{}</a></td><td class=\"num\">{}</td>"
                     "<td class=\"num\">{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td>"
                     "<td>{}</td></tr>\n",
                     s.failing() ? " class=\"failing\"" : "", i, e(s.group), s.checks,
                     s.checks - s.failed, s.failed, run_time(s.wall_s),
                     verdict(!s.failing(), "pass", "FAIL"));
  }
  return h + "</table>\n";
}

std::string figures_html(const Report& r, const std::vector<CaseSummary>& summary,
                         const std::string& out_dir) {
  const auto figures = page_figures(r, summary);
  if (figures.empty()) return {};
  std::string h = "<h2 id=\"figures\">Figures</h2>\n";
  for (const FigureRef* f : figures) h += figure_html(*f, out_dir);
  return h;
}

std::string claims_html(const Report& r) {
  std::string h;
  for (std::size_t i = 0; i < r.claims.size(); ++i) {
    const ClaimsTable& t = r.claims[i];
    h += fmt::format("<h2 id=\"claims-{}\">{}</h2>\n", i, e(claims_title(t)));
    if (!t.source.empty()) h += fmt::format("<p>Source: {}</p>\n", e(t.source));
    h += "<table>\n<tr><th>claim</th><th>paper</th><th>ours</th><th>verdict</th><th>note</th>"
         "</tr>\n";
    for (const auto& c : t.rows)
      h += fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
                       e(c.claim), e(c.paper_value), e(c.our_value),
                       verdict(c.holds, "holds", "does not hold"), e(c.note));
    h += "</table>\n";
  }
  return h;
}

std::string sections_html(const Report& r) {
  std::string h;
  for (std::size_t i = 0; i < r.sections.size(); ++i) {
    h += fmt::format("<h2 id=\"section-{}\">{}</h2>\n", i, e(r.sections[i].title));
    for (const auto& p : r.sections[i].paragraphs) h += fmt::format("<p>{}</p>\n", e(p));
  }
  return h;
}

std::string tables_html(const Report& r) {
  std::string h;
  for (std::size_t i = 0; i < r.tables.size(); ++i) {
    const DataTable& t = r.tables[i];
    h += fmt::format("<h2 id=\"table-{}\">{}</h2>\n<table>\n<tr>", i, e(t.title));
    for (const auto& c : t.header) h += fmt::format("<th>{}</th>", e(c));
    h += "</tr>\n";
    for (const auto& row : t.rows) {
      h += "<tr>";
      for (const auto& c : row) h += fmt::format("<td>{}</td>", e(c));
      h += "</tr>\n";
    }
    h += "</table>\n";
    if (!t.caption.empty()) h += fmt::format("<p>{}</p>\n", e(t.caption));
  }
  return h;
}

std::string check_row_html(const CheckRow& c) {
  return fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td><td class=\"num\">{}</td>"
                     "<td class=\"num\">{}</td><td>{}</td><td class=\"msg\">{}</td></tr>\n",
                     e(c.group), e(c.name), e(c.norm), num(c.value), num(c.tolerance),
                     verdict(c.pass, "pass", "FAIL"), c.pass ? "" : e(c.message));
}

std::string case_checks_html(const Report& r, const CaseSummary& s) {
  if (s.checks == 0) return "<p>No check rows.</p>\n";
  std::string h = "<table>\n<tr><th>case</th><th>check</th><th>norm</th><th>value</th>"
                  "<th>tolerance</th><th>result</th><th>message</th></tr>\n";
  for (const auto& c : r.checks)
    if (c.group == s.group) h += check_row_html(c);
  return h + "</table>\n";
}

// Every check row, a collapsible block per case in the summary's order, with the case's figures:
// a failing case's block is open (its rows and overlays are what the reader came for), a passing
// one's closed (1,000+ rows would bury the page otherwise).
std::string checks_html(const Report& r, const std::vector<CaseSummary>& summary,
                        const std::string& out_dir) {
  if (summary.empty()) return {};
  std::string h = "<h2 id=\"checks\">Checks per case</h2>\n"
                  "<p>Every check row and golden overlay, one block per case in the summary's "
                  "order; the blocks of failing cases are open.</p>\n";
  for (std::size_t i = 0; i < summary.size(); ++i) {
    const CaseSummary& s = summary[i];
    h += fmt::format("<details id=\"checks-{}\"{}>\n<summary>{}: {}, {} failed {}</summary>\n",
                     i, s.failing() ? " open" : "", e(s.group), checks_count(s.checks), s.failed,
                     verdict(!s.failing(), "pass", "FAIL"));
    h += case_checks_html(r, s);
    for (const auto& f : r.figures)
      if (f.group == s.group) h += figure_html(f, out_dir);
    h += "</details>\n";
  }
  return h;
}

std::string notes_html(const Report& r) {
  if (r.notes.empty()) return {};
  std::string h = "<h2 id=\"notes\">Notes</h2>\n<ul>\n";
  for (const auto& n : r.notes) h += fmt::format("<li>{}</li>\n", e(n));
  return h + "</ul>\n";
}

}  // namespace

void Report::append(const Report& o) {
  checks.insert(checks.end(), o.checks.begin(), o.checks.end());
  figures.insert(figures.end(), o.figures.begin(), o.figures.end());
  claims.insert(claims.end(), o.claims.begin(), o.claims.end());
  sections.insert(sections.end(), o.sections.begin(), o.sections.end());
  tables.insert(tables.end(), o.tables.begin(), o.tables.end());
  notes.insert(notes.end(), o.notes.begin(), o.notes.end());
  runs.insert(runs.end(), o.runs.begin(), o.runs.end());
}

std::size_t Report::failures() const {
  return static_cast<std::size_t>(
      std::count_if(checks.begin(), checks.end(), [](const CheckRow& c) { return !c.pass; }));
}

std::vector<CaseSummary> case_summaries(const Report& r) {
  std::vector<CaseSummary> all;
  const auto of = [&all](const std::string& group) -> CaseSummary& {
    const auto it = std::find_if(all.begin(), all.end(),
                                 [&](const CaseSummary& s) { return s.group == group; });
    if (it != all.end()) return *it;
    return all.emplace_back(CaseSummary{group});
  };
  for (const auto& c : r.checks) {
    CaseSummary& s = of(c.group);
    ++s.checks;
    if (!c.pass) ++s.failed;
  }
  for (const auto& run : r.runs) {
    CaseSummary& s = of(run.group);
    s.wall_s = std::max(s.wall_s, 0.0) + run.wall_s;
  }
  std::stable_partition(all.begin(), all.end(), [](const CaseSummary& s) { return s.failing(); });
  return all;
}

std::string report_html(const Report& r, const std::string& out_dir) {
  const std::vector<CaseSummary> summary = case_summaries(r);
  std::string h = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  h += fmt::format("<title>{}</title>\n{}</head>\n<body>\n<h1>{}</h1>\n", e(r.title), style,
                   e(r.title));
  for (const auto& l : r.header_lines) h += fmt::format("<p>{}</p>\n", e(l));
  h += contents_html(r, summary);
  h += summary_html(r, summary);
  h += figures_html(r, summary, out_dir);
  h += claims_html(r);
  h += sections_html(r);
  h += tables_html(r);
  h += checks_html(r, summary, out_dir);
  h += notes_html(r);
  h += "</body>\n</html>\n";
  return h;
}

std::string write_html_report(const Report& r, const std::string& out_dir) {
  fs::create_directories(out_dir);
  const std::string path = (fs::path(out_dir) / "index.html").string();
  write_file_atomically(path, report_html(r, out_dir));
  return path;
}

}  // namespace ttdyn::harness::report
