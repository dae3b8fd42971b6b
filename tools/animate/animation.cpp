#include "tools/animate/animation.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cosim/number_text.h"
#include "cosim/output_file.h"
#include "tools/analysis/run_series.h"
#include "tools/report/html_text.h"
#include "tools/run/launcher.h"

namespace aerocosim {
namespace {

namespace fs = std::filesystem;

std::string readWhole(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Millimetres are enough for a picture; fewer digits make a smaller page.
double rounded(double v) { return std::round(v * 1e4) / 1e4; }

/// Quantities shown beside a panel, where the run has them: name, column, unit, digits.
struct Readout {
  const char* name;
  const char* column;
  const char* unit;
  int digits;
};
constexpr Readout kReadouts[] = {
    {"spring deflection", "spring_deflection", "rad", 4}, {"position error", "e_p", "m", 4}, {"thrust", "u_t", "N", 2}};

struct Extent {
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  void add(double x, double y) {
    x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  }
};

/// One run's frames for the player: times, segments per frame, readouts.
nlohmann::json runFrames(const RunSeries& s, const std::string& label, double fps, Extent& extent) {
  const auto& t = s.ticks.column("t").values;
  const double step_s = s.meta.step_s > 0 ? s.meta.step_s : 1e-3;
  const std::size_t every = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(1.0 / (fps * step_s))));
  nlohmann::json times = nlohmann::json::array(), frames = nlohmann::json::array();
  std::vector<std::size_t> rows;
  for (std::size_t r = 0; r < s.ticks.rows(); r += every) rows.push_back(r);
  if (!rows.empty() && rows.back() + 1 < s.ticks.rows()) rows.push_back(s.ticks.rows() - 1);  // the last instant too
  for (const std::size_t r : rows) {
    nlohmann::json frame = nlohmann::json::array();
    for (const auto& g : s.tabulator->sketch(s.vehicleRow(r).data())) {
      frame.insert(frame.end(), {rounded(g.x0), rounded(g.y0), rounded(g.x1), rounded(g.y1), g.part});
      extent.add(g.x0, g.y0);
      extent.add(g.x1, g.y1);
    }
    times.push_back(rounded(t[r]));
    frames.push_back(std::move(frame));
  }
  nlohmann::json readouts = nlohmann::json::array();
  for (const auto& ro : kReadouts) {
    if (!s.ticks.hasData(ro.column)) continue;
    const auto& v = s.ticks.column(ro.column).values;
    nlohmann::json values = nlohmann::json::array();
    for (const std::size_t r : rows) values.push_back(std::isfinite(v[r]) ? v[r] : 0.0);
    readouts.push_back({{"name", ro.name}, {"unit", ro.unit}, {"digits", ro.digits}, {"values", values}});
  }
  const auto plane = s.tabulator->sketchPlane();
  return {{"label", label},           {"t", times},
          {"frames", frames},         {"readouts", readouts},
          {"x_label", plane.x_label}, {"y_label", plane.y_label},
          {"flip_y", plane.flip_y}};
}

/// `</script>` would end the element the data sits in: written as `<\/script>` (the same JSON).
std::string scriptSafe(std::string text) {
  for (std::size_t at = 0; (at = text.find("</", at)) != std::string::npos; at += 3) text.replace(at, 2, "<\\/");
  return text;
}

}  // namespace

int animateCommand(const AnimationOptions& o) {
  const std::string web = o.web_dir.empty() ? executableDir() + "/../share/aerocosim/web" : o.web_dir;
  const std::string three_path = web + "/three.min.js", player_path = web + "/player.js";
  for (const auto& f : {three_path, player_path})
    if (!fs::exists(f)) {
      std::cerr << "aerocosim animate: " << f << " is missing: the build puts three.js there from npm "
                << "(npm must be installed when the build is configured: scripts/setup.sh installs it)" << std::endl;
      return 2;
    }
  if (!(o.fps > 0 && o.fps <= 1000)) {
    std::cerr << "aerocosim animate: --fps " << o.fps << " must be in (0, 1000]" << std::endl;
    return 2;
  }
  for (const auto& d : o.runs)
    if (!fs::exists(d + "/log.lcm")) {
      std::cerr << "aerocosim animate: " << d << " is not a run directory (no log.lcm)" << std::endl;
      return 2;
    }
  if (fs::exists(o.out_dir) && !(fs::is_directory(o.out_dir) && fs::is_empty(o.out_dir))) {
    std::cerr << "aerocosim animate: " << o.out_dir << " exists and is not empty; choose another --out (nothing "
              << "was overwritten)" << std::endl;
    return 2;
  }
  nlohmann::json runs = nlohmann::json::array();
  Extent extent;
  int code = 0;
  std::string vehicle;
  for (const auto& d : o.runs) {
    try {
      const RunSeries s = loadRunSeries(d);
      if (!vehicle.empty() && s.meta.vehicle != vehicle) {
        std::cerr << "aerocosim animate: " << d << " is a " << s.meta.vehicle << " run, the others " << vehicle
                  << ": side by side, runs of one vehicle" << std::endl;
        return 2;
      }
      vehicle = s.meta.vehicle;
      if (!s.complete()) {
        std::cerr << "aerocosim animate: " << s.incompleteness() << "; drawn as logged" << std::endl;
        code = 1;
      }
      const std::string name = fs::path(d).lexically_normal().filename().string();
      const std::string label = name == s.meta.case_name ? name : name + " (" + s.meta.case_name + ")";
      runs.push_back(runFrames(s, label, o.fps, extent));
    } catch (const std::exception& e) {
      std::cerr << "aerocosim animate: " << e.what() << std::endl;
      return 1;
    }
  }
  if (!std::isfinite(extent.x0)) {
    std::cerr << "aerocosim animate: the runs hold no state to draw" << std::endl;
    return 1;
  }
  // A margin, and equal scales on both axes (a metre is as long across as up).
  const double margin = 0.08 * std::max(extent.x1 - extent.x0, extent.y1 - extent.y0) + 0.05;
  extent.x0 -= margin, extent.x1 += margin, extent.y0 -= margin, extent.y1 += margin;
  const int width = o.runs.size() > 2 ? 420 : 560;
  const double aspect = (extent.y1 - extent.y0) / (extent.x1 - extent.x0);
  const int height = std::clamp(static_cast<int>(width * aspect), 200, 900);
  const double need = (extent.x1 - extent.x0) * height / width - (extent.y1 - extent.y0);
  if (need > 0) extent.y0 -= need / 2, extent.y1 += need / 2;
  const double widen = (extent.y1 - extent.y0) * width / height - (extent.x1 - extent.x0);
  if (widen > 0) extent.x0 -= widen / 2, extent.x1 += widen / 2;
  const nlohmann::json data = {{"runs", runs},
                               {"extent", {extent.x0, extent.x1, extent.y0, extent.y1}},
                               {"frame_s", 1.0 / o.fps},
                               {"width", width},
                               {"height", height}};
  std::string title;
  for (const auto& r : runs) title += (title.empty() ? "" : " | ") + r["label"].get<std::string>();
  try {
    fs::create_directories(o.out_dir);
    OutputFile page(o.out_dir + "/index.html");
    auto& out = page.stream();
    out << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>aerocosim animate: "
        << htmlText(title) << "</title>\n<style>\n"
        << "body{font-family:sans-serif;margin:16px;color:#222}\n"
        << "#controls{display:flex;gap:12px;align-items:center;margin:8px 0}\n"
        << "#scrub{flex:1}\n#panels{display:flex;flex-wrap:wrap;gap:16px}\n"
        << ".panel{border:1px solid #ccc;padding:6px}\n.label{font-weight:bold;margin-bottom:4px}\n"
        << ".readout{font-size:13px;color:#555;min-height:1.2em}\n.key span{margin-right:12px}\n"
        << "</style></head>\n<body data-status=\"loading\">\n<h1>" << htmlText(title) << "</h1>\n"
        << "<div id=\"controls\"><button id=\"play\">play</button>"
        << "<input id=\"scrub\" type=\"range\" min=\"0\" value=\"0\">"
        << "<label>speed <select id=\"speed\"><option value=\"0.1\">0.1x</option><option value=\"0.25\">0.25x"
        << "</option><option value=\"0.5\">0.5x</option><option value=\"1\" selected>1x</option>"
        << "<option value=\"2\">2x</option><option value=\"5\">5x</option><option value=\"10\">10x</option>"
        << "</select></label><span id=\"time\"></span></div>\n"
        << "<div class=\"key\"><span style=\"color:#1f4e9c\">body</span><span style=\"color:#d2691e\">arm / "
        << "link</span><span style=\"color:#2e8b57\">end effector / propeller axis</span>"
        << "<span style=\"color:#b22222\">free body (a thrown object)</span>"
        << "<span style=\"color:#e9a3a3\">its flight so far</span> " << htmlText(runs[0]["x_label"].get<std::string>())
        << " across, " << htmlText(runs[0]["y_label"].get<std::string>())
        << (runs[0]["flip_y"].get<bool>() ? " drawn downwards" : " upwards") << "; every panel at one scale, "
        << htmlText(runs[0]["x_label"].get<std::string>()) << " " << shortestNumber(rounded(extent.x0)) << " to "
        << shortestNumber(rounded(extent.x1)) << ", " << htmlText(runs[0]["y_label"].get<std::string>()) << " "
        << shortestNumber(rounded(extent.y0)) << " to " << shortestNumber(rounded(extent.y1)) << "</div>\n"
        << "<div id=\"note\"></div>\n<div id=\"panels\"></div>\n"
        << "<script type=\"application/json\" id=\"runs\">" << scriptSafe(data.dump()) << "</script>\n"
        << "<script>\n"
        << readWhole(three_path) << "\n</script>\n<script>\n"
        << readWhole(player_path) << "\n</script>\n</body></html>\n";
    page.commit();
  } catch (const std::exception& e) {
    std::cerr << "aerocosim animate: " << e.what() << std::endl;
    return 1;
  }
  std::cout << "animation of " << runs.size() << " run" << (runs.size() == 1 ? "" : "s") << " in " << o.out_dir
            << "/index.html (open it in a browser; nothing is fetched from the network)" << std::endl;
  return code;
}

}  // namespace aerocosim
