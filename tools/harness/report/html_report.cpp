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

}  // namespace

void Report::append(const Report& o) {
  checks.insert(checks.end(), o.checks.begin(), o.checks.end());
  figures.insert(figures.end(), o.figures.begin(), o.figures.end());
  claims.insert(claims.end(), o.claims.begin(), o.claims.end());
  sections.insert(sections.end(), o.sections.begin(), o.sections.end());
  tables.insert(tables.end(), o.tables.begin(), o.tables.end());
  notes.insert(notes.end(), o.notes.begin(), o.notes.end());
}

std::size_t Report::failures() const {
  return static_cast<std::size_t>(
      std::count_if(checks.begin(), checks.end(), [](const CheckRow& c) { return !c.pass; }));
}

std::string report_html(const Report& r, const std::string& out_dir) {
  const auto e = [](const std::string& s) { return html_escaped(s); };
  std::string h = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  h += fmt::format("<title>{}</title>\n{}</head>\n<body>\n<h1>{}</h1>\n", e(r.title), style,
                   e(r.title));
  for (const auto& l : r.header_lines) h += fmt::format("<p>{}</p>\n", e(l));

  const std::size_t failed = r.failures();
  if (!r.checks.empty()) {  // a page of results without checks (`ttdyn paper`) has no verdict
    h += fmt::format("<h2 id=\"checks\">Checks</h2>\n<p>{} checks, {} passed, {} failed: {}</p>\n",
                     r.checks.size(), r.checks.size() - failed, failed,
                     verdict(failed == 0, "ALL PASS", "FAILURES"));
    h += "<table>\n<tr><th>case</th><th>check</th><th>norm</th><th>value</th><th>tolerance</th>"
         "<th>result</th><th>message</th></tr>\n";
    for (const auto& c : r.checks)
      h += fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td><td class=\"num\">{}</td>"
                       "<td class=\"num\">{}</td><td>{}</td><td class=\"msg\">{}</td></tr>\n",
                       e(c.group), e(c.name), e(c.norm), num(c.value), num(c.tolerance),
                       verdict(c.pass, "pass", "FAIL"), c.pass ? "" : e(c.message));
    h += "</table>\n";
  }

  for (const auto& t : r.claims) {
    h += fmt::format("<h2>{}</h2>\n", e(t.title.empty() ? "Paper claims" : t.title));
    if (!t.source.empty()) h += fmt::format("<p>Source: {}</p>\n", e(t.source));
    h += "<table>\n<tr><th>claim</th><th>paper</th><th>ours</th><th>verdict</th><th>note</th>"
         "</tr>\n";
    for (const auto& c : t.rows)
      h += fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
                       e(c.claim), e(c.paper_value), e(c.our_value),
                       verdict(c.holds, "holds", "does not hold"), e(c.note));
    h += "</table>\n";
  }

  for (const auto& s : r.sections) {
    h += fmt::format("<h2>{}</h2>\n", e(s.title));
    for (const auto& p : s.paragraphs) h += fmt::format("<p>{}</p>\n", e(p));
  }

  for (const auto& t : r.tables) {
    h += fmt::format("<h2>{}</h2>\n<table>\n<tr>", e(t.title));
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

  if (!r.figures.empty()) {
    h += "<h2 id=\"figures\">Figures</h2>\n";
    for (const auto& f : r.figures) {
      const std::string png = relative_to(f.png, out_dir);
      const std::string svg = relative_to(f.svg, out_dir);
      h += "<figure>\n";
      h += fmt::format("<img src=\"{}\" alt=\"{}\">\n", e(png), e(f.title));
      h += fmt::format("<figcaption>{}{}{}</figcaption>\n", e(f.title),
                       f.caption.empty() ? "" : " — " + e(f.caption),
                       svg.empty() ? "" : fmt::format(" (<a href=\"{}\">svg</a>)", e(svg)));
      h += "</figure>\n";
    }
  }

  if (!r.notes.empty()) {
    h += "<h2>Notes</h2>\n<ul>\n";
    for (const auto& n : r.notes) h += fmt::format("<li>{}</li>\n", e(n));
    h += "</ul>\n";
  }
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
