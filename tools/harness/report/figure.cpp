#include "tools/harness/report/figure.hpp"

#include <algorithm>
#include <cctype>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>
#include <unistd.h>

#include "tools/harness/io/atomic_file.hpp"
#include "tools/harness/io/interruption.hpp"
#include "tools/harness/io/text_quoting.hpp"

// gnuplot-iostream pulls in Boost.Iostreams; its own headers are not warning-clean.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-parameter"
#pragma GCC diagnostic ignored "-Wpedantic"
#include <gnuplot-iostream.h>
#pragma GCC diagnostic pop

namespace ttdyn::harness {
namespace fs = std::filesystem;
namespace {

// The gnuplot binary: $TTDYN_GNUPLOT if set, else the first `gnuplot` on PATH, else
// /usr/bin/gnuplot. Empty when none is executable.
std::string find_gnuplot() {
  if (const char* env = std::getenv("TTDYN_GNUPLOT"); env && *env)
    return ::access(env, X_OK) == 0 ? std::string(env) : std::string();
  if (const char* path = std::getenv("PATH")) {
    std::stringstream dirs(path);
    std::string d;
    while (std::getline(dirs, d, ':')) {
      if (d.empty()) continue;
      const std::string candidate = d + "/gnuplot";
      if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    }
  }
  return ::access("/usr/bin/gnuplot", X_OK) == 0 ? "/usr/bin/gnuplot" : "";
}

std::string script(const Figure& fig) {
  std::string s;
  s += fmt::format("# {} — written by ttdyn (tools/harness/report/figure.cpp).\n", fig.name);
  s += fmt::format("# Rebuild without rerunning the model: gnuplot {}.gp (in this folder).\n",
                   fig.name);
  s += fmt::format("# Data: {}.dat, one block per series (index 0, 1, ...), columns x y.\n",
                   fig.name);
  // Every string from a case or golden file goes through gnuplot_quoted: single-quoted, so
  // gnuplot runs no `backquote` and expands no @macro in it.
  s += fmt::format("set title {} noenhanced\n", gnuplot_quoted(fig.title));
  s += fmt::format("set xlabel {} noenhanced\n", gnuplot_quoted(fig.xlabel));
  s += fmt::format("set ylabel {} noenhanced\n", gnuplot_quoted(fig.ylabel));
  s += "set grid\nset key outside bottom center horizontal noenhanced\n";
  if (fig.logx) s += "set logscale x\n";
  if (fig.logy) s += "set logscale y\n";
  std::string plot = "plot ";
  for (std::size_t i = 0; i < fig.series.size(); ++i) {
    if (i) plot += ", \\\n     ";
    plot += fmt::format("{} index {} using 1:2 with {} title {}", gnuplot_quoted(fig.name + ".dat"),
                        i, fig.series[i].style, gnuplot_quoted(fig.series[i].title));
  }
  s += fmt::format("set terminal pngcairo size 1000,600 noenhanced\nset output {}\n{}\n",
                   gnuplot_quoted(fig.name + ".png"), plot);
  s += fmt::format("set terminal svg size 1000,600 dynamic noenhanced\nset output {}\n"
                   "replot\nset output\n", gnuplot_quoted(fig.name + ".svg"));
  return s;
}

std::string data(const Figure& fig) {
  std::string s;
  for (std::size_t i = 0; i < fig.series.size(); ++i) {
    const auto& ser = fig.series[i];
    if (i) s += "\n\n";  // two blank lines separate gnuplot index blocks
    s += fmt::format("# series {}: {}\n", i, single_line(ser.title));
    for (std::size_t k = 0; k < ser.x.size(); ++k)
      s += fmt::format("{:.10e} {:.10e}\n", ser.x[k], ser.y[k]);
  }
  return s;
}

void write_text(const fs::path& p, const std::string& text) {
  write_file_atomically(p.string(), text);  // temporary + rename; OutputError naming p
}

}  // namespace

FigureFiles write_figure(const Figure& fig, const std::string& dir) {
  const bool stem_ok = !fig.name.empty() && std::all_of(fig.name.begin(), fig.name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-';
  });
  if (!stem_ok)
    throw std::runtime_error("write_figure: figure name '" + fig.name +
                             "' must match [A-Za-z0-9_.-]+");
  if (fig.series.empty()) throw std::runtime_error("write_figure: " + fig.name + ": no series");
  for (const auto& s : fig.series) {
    if (s.x.size() != s.y.size())
      throw std::runtime_error(fmt::format("write_figure: {}: series '{}' has {} x and {} y values",
                                           fig.name, s.title, s.x.size(), s.y.size()));
    if (s.style != "lines" && s.style != "points" && s.style != "linespoints")
      throw std::runtime_error("write_figure: " + fig.name + ": unknown style '" + s.style + "'");
  }
  const std::string gnuplot = find_gnuplot();
  if (gnuplot.empty())
    throw std::runtime_error("write_figure: gnuplot not found (looked at $TTDYN_GNUPLOT, PATH and "
                             "/usr/bin/gnuplot): install the Debian package gnuplot-nox");

  const OutputSection drawing;  // a signal's watchdog waits for the figure (interruption.hpp)
  const fs::path folder = fs::absolute(dir);
  fs::create_directories(folder);
  FigureFiles files;
  files.gp = (folder / (fig.name + ".gp")).string();
  files.dat = (folder / (fig.name + ".dat")).string();
  files.png = (folder / (fig.name + ".png")).string();
  files.svg = (folder / (fig.name + ".svg")).string();
  write_text(files.dat, data(fig));
  write_text(files.gp, script(fig));
  for (const auto* out : {&files.png, &files.svg}) fs::remove(*out);

  // gnuplot reads its commands from the pipe; a non-interactive gnuplot stops at the first error,
  // so the marker printed after the script (to stderr, captured in the log) proves it completed.
  const fs::path log = folder / (fig.name + ".gnuplot.log");
  const std::string marker = "ttdyn-figure-complete";
  // If gnuplot dies before reading the pipe, a write must fail with EPIPE rather than kill us.
  struct IgnoreSigpipe {
    void (*previous)(int) = std::signal(SIGPIPE, SIG_IGN);
    ~IgnoreSigpipe() { std::signal(SIGPIPE, previous); }
  } ignore_sigpipe;
  {
    Gnuplot gp(shell_quoted(gnuplot) + " 2>" + shell_quoted(log.string()) + " >&2");
    gp << "cd " << gnuplot_quoted(folder.string()) << "\n"
       << "load " << gnuplot_quoted(fig.name + ".gp") << "\n"
       << "print \"" << marker << "\"\n"
       << "exit\n";
  }  // the destructor flushes and waits for gnuplot (pclose)
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  const bool complete = text.str().find(marker) != std::string::npos;
  for (const auto* out : {&files.png, &files.svg})
    if (!complete || !fs::exists(*out) || fs::file_size(*out) == 0) {
      for (const auto* o : {&files.png, &files.svg}) fs::remove(*o);  // never keep half an image
      throw std::runtime_error(fmt::format("write_figure: gnuplot failed on {}: {}", files.gp,
                                           text.str().empty() ? "no output" : text.str()));
    }
  fs::remove(log);
  return files;
}

}  // namespace ttdyn::harness
