#include "tools/report/report_plots.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "cosim/output_file.h"
#include "tools/cli/cli_util.h"

namespace aerocosim {
namespace {

/// A gnuplot string literal (single quotes; a quote is doubled).
std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

// The legend inside the plot, across its top, over headroom the y range keeps free for it
// (set offsets in each figure): no blank strip beside the plot.
const char* kKeyInside = "set key inside top center horizontal maxrows 2 box opaque samplen 2.5 width 1\n";

const char* kPreamble =
    "# Written by `aerocosim report`; run from the report directory: gnuplot plots/plots.gp\n"
    "set terminal pngcairo size 1000,330 font 'sans,9' noenhanced\n"
    "set datafile separator '\\t'\n"
    "set datafile missing 'NaN'\n"
    "set grid lc rgb '#dddddd'\n"
    "set border lc rgb '#555555'\n"
    "set linetype 1 lc rgb '#1f77b4' lw 1.4\n"
    "set linetype 2 lc rgb '#d62728' lw 1.4\n"
    "set linetype 3 lc rgb '#2ca02c' lw 1.4\n"
    "set linetype 4 lc rgb '#9467bd' lw 1.4\n"
    "set linetype 5 lc rgb '#ff7f0e' lw 1.4\n"
    "set linetype 6 lc rgb '#8c564b' lw 1.4\n"
    "set linetype 7 lc rgb '#e377c2' lw 1.4\n"
    "set linetype 8 lc rgb '#17becf' lw 1.4\n"
    "set linetype cycle 8\n";

}  // namespace

std::string findOnPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/bin:/bin");
  std::string d;
  while (std::getline(dirs, d, ':')) {
    const std::string p = (d.empty() ? "." : d) + "/" + program;
    if (::access(p.c_str(), X_OK) == 0) return p;
  }
  return "";
}

GnuplotScript::GnuplotScript(std::string report_dir)
    : dir_(std::move(report_dir)), text_(std::string(kPreamble) + kKeyInside) {}

std::string GnuplotScript::nextPng() {
  char name[32];
  std::snprintf(name, sizeof(name), "plots/fig%02d.png", ++figures_);
  return name;
}

std::string GnuplotScript::timePlot(const std::string& title, const std::string& y_label,
                                    const std::vector<Curve>& curves, const std::vector<Band>& bands,
                                    const std::vector<double>& horizontal_lines,
                                    const std::vector<VerticalMark>& marks) {
  const std::string png = nextPng();
  std::ostringstream o;
  o << "\nset output " << quoted(png) << "\nset title " << quoted(title) << "\nset xlabel 't [s]'\nset ylabel "
    << quoted(y_label)
    << "\nset size noratio\nset yrange [*:*] noreverse\nset xrange [*:*]\nunset colorbox\n"
    // The same plot area in every time figure, so they line up; the top 22 % of the y range is
    // the legend's.
    << "set lmargin at screen 0.08\nset rmargin at screen 0.97\nset offsets 0, 0, graph 0.22, 0\n";
  o << "unset arrow\nunset label\n";
  for (std::size_t i = 0; i < marks.size(); ++i) {
    const VerticalMark& m = marks[i];
    o << "set arrow from " << shortestNumber(m.t) << ", graph 0 to " << shortestNumber(m.t)
      << ", graph 1 nohead dt 3 lc " << m.color << "\n";
    // Labels of events close in time are stacked, not drawn over each other; at the bottom,
    // clear of the legend across the top.
    o << "set label " << quoted(m.label) << " at " << shortestNumber(m.t) << ", graph " << 0.04 + 0.07 * m.level
      << " left offset 0.3,0 tc lt " << m.color << " font 'sans,7'\n";
  }
  std::vector<std::string> items;
  // A column as drawn: times its scale when there is one (gnuplot's $N * k).
  const auto scaled = [](int column, double scale) {
    return scale == 1.0 ? std::to_string(column) : "($" + std::to_string(column) + " * " + shortestNumber(scale) + ")";
  };
  for (const auto& b : bands)
    items.push_back(quoted(b.file) + " using 1:" + scaled(b.lo_column, b.scale) + ":" + scaled(b.hi_column, b.scale) +
                    " with filledcurves fs transparent solid 0.25 noborder lc " + std::to_string(b.color) + " title " +
                    quoted(b.title));
  for (const auto& c : curves) {
    const std::string y = c.scale == 1.0 ? "$" + std::to_string(c.y_column) : scaled(c.y_column, c.scale);
    const std::string expr = c.where_column > 0
                                 ? "(column(" + std::to_string(c.where_column) + ") > 0.5 ? " + y + " : NaN)"
                                 : scaled(c.y_column, c.scale);
    items.push_back(quoted(c.file) + " using 1:" + expr +
                    (c.points ? " with points pt 7 ps 0.35" : " with lines dt " + std::to_string(c.dash)) + " lc " +
                    std::to_string(c.color) + " title " + quoted(c.title));
  }
  for (std::size_t i = 0; i < horizontal_lines.size(); ++i)
    items.push_back(shortestNumber(horizontal_lines[i]) + " with lines dt 2 lc rgb '#333333' " +
                    (i == 0 ? "title 'limits'" : "notitle"));
  o << "plot ";
  for (std::size_t i = 0; i < items.size(); ++i) o << (i ? ", \\\n     " : "") << items[i];
  o << "\n";
  text_ += o.str();
  return png;
}

void stackLabels(std::vector<VerticalMark>& marks, double span_s) {
  // A 7-point sans character is about 1/170 of the plot's width (1000 px, 0.89 of it the plot).
  const double per_char = span_s / 170.0;
  std::vector<double> free_from(kLabelLevels, -std::numeric_limits<double>::infinity());
  for (auto& m : marks) {
    int level = 0;
    while (level < kLabelLevels && free_from[static_cast<std::size_t>(level)] > m.t) ++level;
    if (level == kLabelLevels)
      level = static_cast<int>(std::min_element(free_from.begin(), free_from.end()) - free_from.begin());
    m.level = level;
    free_from[static_cast<std::size_t>(level)] = m.t + per_char * static_cast<double>(m.label.size() + 2);
  }
}

std::string GnuplotScript::metricPlot(const std::string& title, const std::string& x_label, const std::string& y_label,
                                      const std::vector<XySeries>& series, bool log_x, bool log_y) {
  const std::string png = nextPng();
  std::ostringstream o;
  o << "\nset output " << quoted(png) << "\nset terminal pngcairo size 1000,420 font 'sans,9' noenhanced"
    << "\nset title " << quoted(title) << "\nset xlabel " << quoted(x_label) << "\nset ylabel " << quoted(y_label)
    << "\nset size noratio\nset yrange [*:*] noreverse\nset xrange [*:*]\n"
    << "set offsets graph 0.05, graph 0.05, graph 0.22, graph 0.06\nunset colorbox\nunset arrow\nunset label\n"
    << "set lmargin at screen 0.08\nset rmargin at screen 0.97\n"
    << (log_x ? "set logscale x\n" : "") << (log_y ? "set logscale y\n" : "");
  o << "plot ";
  for (std::size_t i = 0; i < series.size(); ++i)
    o << (i ? ", \\\n     " : "") << quoted(series[i].file) << " using 1:2:3 with yerrorlines pt 7 ps 0.8 lc "
      << series[i].color << " title " << quoted(series[i].title);
  o << "\nunset logscale\nset offsets 0, 0, 0, 0\nset terminal pngcairo size 1000,330 font 'sans,9' noenhanced\n";
  text_ += o.str();
  return png;
}

std::string GnuplotScript::xyPlot(const std::string& title, const std::string& x_label, const std::string& y_label,
                                  bool log_x, bool log_y, double x_min, double x_max,
                                  const std::vector<XySeries>& series, const std::vector<LevelLine>& levels) {
  const std::string png = nextPng();
  std::ostringstream o;
  o << "\nset output " << quoted(png) << "\nset terminal pngcairo size 1000,420 font 'sans,9' noenhanced"
    << "\nset title " << quoted(title) << "\nset xlabel " << quoted(x_label) << "\nset ylabel " << quoted(y_label)
    << "\nset size noratio\nset yrange [*:*] noreverse\nset xrange [" << shortestNumber(x_min) << ":"
    << shortestNumber(x_max)
    << "]\nset offsets 0, 0, graph 0.22, graph 0.06\nunset colorbox\nunset arrow\nunset label\n"
    << "set lmargin at screen 0.08\nset rmargin at screen 0.97\n"
    << (log_x ? "set logscale x\n" : "") << (log_y ? "set logscale y\n" : "");
  std::vector<std::string> items;
  for (const auto& s : series)
    items.push_back(quoted(s.file) + " using 1:($" + std::to_string(s.y_column) + ") with linespoints pt 7 ps 0.8 lc " +
                    std::to_string(s.color) + " title " + quoted(s.title));
  for (const auto& l : levels)
    if (!log_y || l.value > 0.0)
      items.push_back(shortestNumber(l.value) + " with lines dt 2 lw 1.6 lc " + std::to_string(l.color) + " title " +
                      quoted(l.title));
  // NaN read as a number (not as 'missing') is an undefined point, which breaks the line.
  o << "unset datafile missing\nplot ";
  for (std::size_t i = 0; i < items.size(); ++i) o << (i ? ", \\\n     " : "") << items[i];
  o << "\nset datafile missing 'NaN'\nunset logscale\nset offsets 0, 0, 0, 0\nset terminal pngcairo size 1000,330 font "
       "'sans,9' noenhanced\n";
  text_ += o.str();
  return png;
}

std::string GnuplotScript::sketch(const std::string& title, const std::string& segments_file,
                                  const std::string& path_file, const std::string& x_label, const std::string& y_label,
                                  bool flip_y, const std::string& object_path_file) {
  const std::string png = nextPng();
  std::ostringstream o;
  o << "\nset output " << quoted(png) << "\nset terminal pngcairo size 1000,440 font 'sans,9' noenhanced\n"
    << "set title " << quoted(title) << "\nset xlabel " << quoted(x_label) << "\nset ylabel " << quoted(y_label)
    << "\nunset arrow\nunset label\nunset lmargin\nunset rmargin\nset size ratio -1\nset xrange [*:*]\nset yrange "
       "[*:*] "
    << (flip_y ? "reverse" : "noreverse")
    << "\nset colorbox\nset cblabel 't [s]'\nset palette rgb 33,13,10\n"
    // Drawn to scale, the arm's pictures fill the plot: the legend stays outside, above it.
    << "set offsets 0, 0, 0, 0\nset key outside top center horizontal box opaque\n";
  o << "plot " << quoted(path_file) << " using 1:2 with lines lc rgb '#aaaaaa' dt 1 title 'end point path', \\\n     ";
  if (!object_path_file.empty())
    o << quoted(object_path_file) << " using 1:2 with lines lc rgb '#555555' dt 2 title 'thrown object', \\\n     ";
  o << quoted(segments_file) << " using 1:2:3:4:5 with vectors nohead lw 1.8 lc palette title 'snapshots'\n";
  o << "set terminal pngcairo size 1000,330 font 'sans,9' noenhanced\nset size noratio\nunset colorbox\n" << kKeyInside;
  text_ += o.str();
  return png;
}

std::string GnuplotScript::vectorFile(const std::string& png, const std::string& vector) {
  return png.substr(0, png.size() - 4) + "." + vector;
}

namespace {

/// The script with each terminal and output in a vector format: the same sizes (pixels for
/// svg; inches at 100 per pixel for pdf) and fonts.
std::string vectorScript(const std::string& text, const std::string& vector) {
  std::istringstream in(text);
  std::ostringstream out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("set terminal pngcairo size ", 0) == 0) {
      int w = 0, h = 0;
      char rest[200] = "";
      if (std::sscanf(line.c_str(), "set terminal pngcairo size %d,%d %199[^\n]", &w, &h, rest) >= 2) {
        if (vector == "pdf")
          line = "set terminal pdfcairo size " + shortestNumber(w / 100.0) + "in," + shortestNumber(h / 100.0) + "in " +
                 rest;
        else
          line = "set terminal svg size " + std::to_string(w) + "," + std::to_string(h) + " " + rest;
      }
    } else if (line.rfind("set output '", 0) == 0 && line.size() > 17 &&
               line.compare(line.size() - 5, 5, ".png'") == 0) {
      line = line.substr(0, line.size() - 5) + "." + vector + "'";
    }
    out << line << "\n";
  }
  return out.str();
}

/// Runs gnuplot on `script` (relative to `dir`), its messages in `log`.
void runGnuplot(const std::string& gnuplot, const std::string& dir, const std::string& script, const std::string& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    if (::chdir(dir.c_str()) != 0) _exit(126);
    if (!std::freopen(log.c_str(), "w", stderr) || !std::freopen("/dev/null", "w", stdout)) _exit(126);
    execl(gnuplot.c_str(), "gnuplot", script.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  if (pid < 0 || waitpid(pid, &status, 0) < 0) throw std::runtime_error("cannot start gnuplot");
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::ifstream in(dir + "/" + log);
    std::string line, last;
    while (std::getline(in, line))
      if (!line.empty()) last = line;
    throw std::runtime_error("gnuplot failed on " + dir + "/" + script + ": " + last + " (all of it in " + dir + "/" +
                             log + ")");
  }
}

}  // namespace

void GnuplotScript::render(const std::string& vector) const {
  const std::string gnuplot = findOnPath("gnuplot");
  if (gnuplot.empty())
    throw std::runtime_error("gnuplot is not installed (apt-get install gnuplot-nox; scripts/setup.sh installs it)");
  std::filesystem::create_directories(dir_ + "/plots");
  std::vector<std::pair<std::string, std::string>> scripts = {{"plots/plots.gp", text_}};
  if (!vector.empty()) scripts.push_back({"plots/plots_" + vector + ".gp", vectorScript(text_, vector)});
  for (const auto& [script, text] : scripts) {
    std::ofstream out(dir_ + "/" + script);
    out << text;
    closeOrThrow(out, dir_ + "/" + script);
    runGnuplot(gnuplot, dir_, script,
               script == "plots/plots.gp" ? "plots/gnuplot.log" : "plots/gnuplot_" + vector + ".log");
  }
}

}  // namespace aerocosim
