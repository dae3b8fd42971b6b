#pragma once
/// @file
/// The report's figures, drawn by gnuplot (Debian gnuplot-nox): a script that writes one PNG
/// per figure from tab-separated data files next to it, kept in the report directory so a
/// figure can be redrawn or restyled by hand (`cd DIR && gnuplot plots/plots.gp`).

#include <string>
#include <vector>

namespace aerocosim {

/// One curve of a time plot: column `y` (1-based) of a data file against column 1 (t).
struct Curve {
  std::string file;  ///< relative to the report directory
  int y_column;
  std::string title;
  int color;            ///< gnuplot line colour index (1...)
  int dash = 1;         ///< dash type (1 solid)
  bool points = false;  ///< small points instead of a line (saturation marks)
  /// Drawn only where this column (1-based, 0: always) is > 0.5 (where an input saturated).
  int where_column = 0;
  double scale = 1.0;  ///< drawn times this (the data files stay SI: errors drawn in mm, mrad)
};

/// A shaded min-max band between two columns of a data file, against column 1.
struct Band {
  std::string file;
  int lo_column, hi_column;
  std::string title;
  int color;
  double scale = 1.0;  ///< drawn times this, as Curve::scale
};

/// One series of an x-y plot (points joined by lines): column `y` against column 1.
struct XySeries {
  std::string file;
  int y_column;
  std::string title;
  int color;
};

/// A constant drawn across an x-y plot, with its title in the key.
struct LevelLine {
  double value;
  std::string title;
  int color;
};

struct VerticalMark {
  double t;
  std::string label;
  int color;
  int level = 0;  ///< the height of its label (0 lowest): labels that would overlap get different ones
};

/// Heights for the labels of `marks` (in time order) so that no two overlap: each takes the
/// lowest level whose last label ends before it starts, a label being as long in time as its
/// characters are wide on a plot of `span_s` seconds; with every level taken, the one freed first.
void stackLabels(std::vector<VerticalMark>& marks, double span_s);
/// How many heights the labels use at most (from the bottom, under the legend).
constexpr int kLabelLevels = 7;

class GnuplotScript {
 public:
  explicit GnuplotScript(std::string report_dir);
  /// A figure against time; returns the PNG's path relative to the report directory.
  std::string timePlot(const std::string& title, const std::string& y_label, const std::vector<Curve>& curves,
                       const std::vector<Band>& bands = {}, const std::vector<double>& horizontal_lines = {},
                       const std::vector<VerticalMark>& marks = {});
  /// A quantity against a parameter (a design curve): each series as points joined by lines
  /// (a missing value, NaN, breaks the line), the levels dashed (on a log y axis only those > 0).
  /// The x axis spans [x_min, x_max] (where the curve is asked for, drawn points or not).
  std::string xyPlot(const std::string& title, const std::string& x_label, const std::string& y_label, bool log_x,
                     bool log_y, double x_min, double x_max, const std::vector<XySeries>& series,
                     const std::vector<LevelLine>& levels = {});
  /// A metric against a varied key of a sweep: each series (a setting of the other keys) as its
  /// mean over the seeds, points joined by lines, with the standard deviation as error bars
  /// (columns x, mean, std of its file; std 0 without seeds); log_x, log_y: logarithmic axes.
  std::string metricPlot(const std::string& title, const std::string& x_label, const std::string& y_label,
                         const std::vector<XySeries>& series, bool log_x = false, bool log_y = false);
  /// A stroboscopic sketch: segments (x0 y0 dx dy t, from `segments_file`) coloured by time,
  /// over the path of a point (x y, from `path_file`) and, if given, a free body's path
  /// (`object_path_file`, dashed); equal axes; y down when flip_y.
  std::string sketch(const std::string& title, const std::string& segments_file, const std::string& path_file,
                     const std::string& x_label, const std::string& y_label, bool flip_y,
                     const std::string& object_path_file = "");
  /// Runs gnuplot on the script; throws std::runtime_error with gnuplot's message if it fails
  /// or is not installed. With `vector` ("svg" or "pdf") every figure is drawn a second time in
  /// that format, beside its PNG (plots/figNN.svg), from plots/plots_VECTOR.gp.
  void render(const std::string& vector = "") const;
  /// The vector file of a figure's PNG path ("plots/fig01.png" -> "plots/fig01.svg").
  static std::string vectorFile(const std::string& png, const std::string& vector);

 private:
  std::string nextPng();
  std::string dir_;
  std::string text_;
  int figures_ = 0;
};

/// Where gnuplot is on the PATH; "" if not installed.
std::string findOnPath(const std::string& program);

}  // namespace aerocosim
