// `aerocosim report` for real: RC vs EC into an HTML page, rendered by headless Chromium, every
// image loaded (the page marks those that did not), a screenshot kept in the build's test-runs
// directory; the omni MAV and a sweep's envelopes; bad input.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "integration/run_helpers.h"

namespace aerocosim::testing {
namespace {

namespace fs = std::filesystem;

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool isPng(const std::string& path) { return readText(path).rfind("\x89PNG\r\n\x1a\n", 0) == 0; }

/// Every <img src> of the page: each must be a PNG file beside it.
std::set<std::string> imagesOf(const std::string& page) {
  std::set<std::string> srcs;
  const std::regex img("<img src=\"([^\"]+)\"");
  for (auto it = std::sregex_iterator(page.begin(), page.end(), img); it != std::sregex_iterator(); ++it)
    srcs.insert((*it)[1]);
  return srcs;
}

/// Chromium (Debian package `chromium`, installed by scripts/setup.sh): never skipped quietly.
std::string chromium() {
  for (const char* name : {"chromium", "chromium-browser"})
    if (runCommand(std::string("command -v ") + name).exit_code == 0) return name;
  return "";
}

void expectEveryImageFile(const std::string& report) {
  const std::string page = readText(report + "/index.html");
  const auto srcs = imagesOf(page);
  EXPECT_FALSE(srcs.empty());
  for (const auto& s : srcs) {
    EXPECT_TRUE(fs::exists(report + "/" + s)) << s;
    EXPECT_TRUE(isPng(report + "/" + s)) << s << " is a PNG";
    EXPECT_EQ(s.find(':'), std::string::npos) << "a file beside the page, nothing from the network: " << s;
  }
  EXPECT_EQ(page.find("http://"), std::string::npos) << "self-contained";
  EXPECT_EQ(page.find("https://"), std::string::npos) << "self-contained";
}

TEST(Report, RigidVersusElasticRendersInHeadlessChromiumWithEveryImage) {
  const std::string browser = chromium();
  ASSERT_FALSE(browser.empty()) << "chromium is not installed: the report's test renders the page in headless "
                                   "Chromium (apt-get install chromium; scripts/setup.sh installs it)";
  const std::string dir = freshDir("report-rc-ec");
  // RC vs EC tracking, and a grasp (t_g = 2.67 s) for the events.
  const std::string rc = shortInProcessRun(dir, "rc_tracking", "3"), ec = shortInProcessRun(dir, "ec_tracking", "3"),
                    grasp = shortInProcessRun(dir, "rc_grasp", "3");
  const CommandResult r =
      runCommand(aerocosim() + " report " + rc + " " + ec + " " + grasp + " --out " + dir + "/report");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expectEveryImageFile(dir + "/report");
  const std::string page = readText(dir + "/report/index.html");
  for (const char* want : {"Flat outputs and references",
                           "Tracking errors",
                           "Inputs, limits and saturation",
                           "Angular velocities (link vs motor)",
                           "Spring deflection and energy",
                           "Stroboscopic sketches",
                           "Metrics",
                           "Aliasing",
                           "elastic joint",
                           "ec_tracking (EC) / rc_tracking (RC) [-]",
                           "rms_p_m [m]",
                           "effort_u_t [N^2 s]",
                           "rc_grasp (RC) / rc_tracking (RC) [-]",
                           "Events",
                           ">grasp<",
                           ">impact_end<",
                           ">model_switch<",
                           "Velocities and end effector (the paper's Fig. 9)",
                           "Measured and true (the paper's Fig. 6)",
                           "PVTOL attitude: true, and as the IMU measures it",
                           "PVTOL body origin z (down): true, and as the camera measures it",
                           "link angle relative to the PVTOL: true, and as the encoder measures it"})
    EXPECT_NE(page.find(want), std::string::npos) << want;
  EXPECT_EQ(page.find(") [unit]</th>"), std::string::npos)
      << "a run column names no literal unit: each row has its own";
  // The measurements are the sensor's own samples, drawn from their own data file.
  EXPECT_TRUE(fs::exists(dir + "/report/data/run0_SENSOR_ATTITUDE.tsv"));
  for (const char* channel : {"SENSOR_ATTITUDE", "SENSOR_POSITION", "SENSOR_JOINT"})
    EXPECT_NE(readText(dir + "/report/plots/plots.gp").find(std::string("run0_") + channel + ".tsv"), std::string::npos)
        << channel;

  // Headless Chromium loads the page from file://; the page's own script marks every image
  // that did not decode (naturalWidth 0) and counts them on <body>.
  const std::string url = "file://" + fs::absolute(dir + "/report/index.html").string();
  const std::string flags = " --headless --no-sandbox --disable-gpu --hide-scrollbars --virtual-time-budget=10000 ";
  const CommandResult dom = runCommand(browser + flags + "--dump-dom '" + url + "' 2>/dev/null");
  ASSERT_EQ(dom.exit_code, 0) << dom.output;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(dom.output, m, std::regex("data-images=\"(\\d+)\" data-broken-images=\"(\\d+)\"")))
      << "the page's load script did not run in Chromium:\n"
      << dom.output.substr(0, 2000);
  EXPECT_EQ(std::stoul(m[1]), imagesOf(page).size()) << "every image of the page";
  EXPECT_EQ(m[2], "0") << "images that did not load in Chromium";
  // The screenshot is kept with the test's runs (test-runs/report-screenshot.png).
  const std::string shot = std::string(AEROCOSIM_TEST_OUT_DIR) + "/report-screenshot.png";
  fs::remove(shot);
  const CommandResult png =
      runCommand(browser + flags + "--window-size=1280,2400 --screenshot=" + shot + " '" + url + "' 2>/dev/null");
  ASSERT_EQ(png.exit_code, 0) << png.output;
  EXPECT_TRUE(isPng(shot)) << shot;
  EXPECT_GT(fs::file_size(shot), 20000u) << "a page with figures, not a blank one";
}

TEST(Report, FlagsAnElasticModeAboveASensorsNyquistFrequency) {
  // The joint encoders at 5 Hz (Nyquist 2.5 Hz) under EC's elastic mode near hover (about 4 Hz):
  // the aliased mode tips the vehicle over within the half second (a lost vehicle, expected here).
  const std::string dir = freshDir("report-aliasing");
  const CommandResult run = runCommand(aerocosim() +
                                       " run ec_tracking --inprocess --no-progress --set duration_s=0.5 "
                                       "--set vehicle.sensor_rates.joint_hz=5 --expect-lost --out " +
                                       dir + "/ec");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const CommandResult r = runCommand(aerocosim() + " report " + dir + "/ec --out " + dir + "/report");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string page = readText(dir + "/report/index.html");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(page, m,
                                std::regex("elastic joint</td><td>([0-9.]+)</td><td class=l>SENSOR_JOINT</td>"
                                           "<td>5</td><td>2.5</td><td>([0-9.]+)</td>.*?ALIASED")))
      << page.substr(page.find("Aliasing"), 3000);
  const double mode = std::stod(m[1]), seen = std::stod(m[2]);
  EXPECT_GT(mode, 3.0);
  EXPECT_LT(mode, 6.0);
  EXPECT_NEAR(seen, std::fabs(mode - 5.0), 2e-3) << "folded into [0, 2.5] Hz";
  EXPECT_NE(page.find("SENSOR_POSITION</td><td>30</td><td>15</td>"), std::string::npos);
}

TEST(Report, AThrowDrawsTheObjectsFlightAsThePapersFig9Does) {
  const std::string dir = freshDir("report-throw");
  const CommandResult run = runCommand(aerocosim() + " run ec_throw --inprocess --no-progress --out " + dir + "/ec");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const CommandResult r = runCommand(aerocosim() + " report " + dir + "/ec --out " + dir + "/report");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string page = readText(dir + "/report/index.html");
  EXPECT_NE(page.find("the thrown object: held, then its ballistic flight"), std::string::npos);
  EXPECT_NE(page.find("the thrown object (crosses) and its flight (dashed)"), std::string::npos);
  EXPECT_NE(readText(dir + "/report/plots/plots.gp").find("'data/object0.tsv' using 1:2"), std::string::npos);
  // The sketch's object path: from the release to the ground (z_g = 0), forwards.
  std::ifstream in(dir + "/report/data/object0.tsv");
  std::string line;
  std::getline(in, line);
  double x = 0, z = 0, first_x = 0;
  int points = 0;
  while (in >> x >> z) first_x = points++ == 0 ? x : first_x;
  EXPECT_GT(points, 10);
  EXPECT_NEAR(z, 0.0, 1e-9);
  EXPECT_GT(x - first_x, 1.0);

  // Two runs: the release both make at t_L is one label per figure, their landings (at other
  // instants) one each; the y axes name their quantities.
  ASSERT_EQ(
      runCommand(aerocosim() + " run ec_throw --inprocess --no-progress --seed 8 --out " + dir + "/ec8").exit_code, 0);
  ASSERT_EQ(runCommand(aerocosim() + " report " + dir + "/ec " + dir + "/ec8 --out " + dir + "/two").exit_code, 0);
  const std::string gp = readText(dir + "/two/plots/plots.gp");
  const auto count = [&](const std::string& what) {
    int n = 0;
    for (auto at = gp.find(what); at != std::string::npos; at = gp.find(what, at + 1)) ++n;
    return n;
  };
  EXPECT_GT(count("set label 'release'"), 5);
  EXPECT_EQ(count("set label 'landing'"), 2 * count("set label 'release'"));
  EXPECT_NE(gp.find("set ylabel 'x_o, z_o [m]'"), std::string::npos);
  // One colour per run in every figure (the quantities told apart by their dashes).
  const std::regex curve("lc (\\d+) title '(ec8?) \\(EC\\): ");
  int curves = 0;
  for (auto it = std::sregex_iterator(gp.begin(), gp.end(), curve); it != std::sregex_iterator(); ++it, ++curves)
    EXPECT_EQ((*it)[1], (*it)[2] == "ec" ? "1" : "2") << (*it)[0];
  EXPECT_GT(curves, 20);
  // Errors are drawn in mm and mrad (the data files stay in m and rad).
  EXPECT_NE(gp.find("set ylabel 'e_x, e_z, e_p [mm]'"), std::string::npos);
  EXPECT_NE(gp.find("set ylabel 'e_theta12 [mrad]'"), std::string::npos);
  EXPECT_NE(gp.find(" * 1000)"), std::string::npos) << "the errors' columns are scaled in the plot";
}

TEST(Report, RunsOfOneScenarioWithOtherSeedsGetEnvelopesWithTheirInputs) {
  const std::string dir = freshDir("report-seeds");
  std::string runs;
  for (const char* seed : {"1", "2"}) {
    const std::string out = dir + "/rc" + seed;
    ASSERT_EQ(runCommand(aerocosim() + " run rc_tracking --inprocess --no-progress --set duration_s=0.5 --seed " +
                         seed + " --out " + out)
                  .exit_code,
              0);
    runs += " " + out;
  }
  // Another setting of the same scenario is another group (alone here: no envelope).
  ASSERT_EQ(runCommand(aerocosim() + " run rc_tracking --inprocess --no-progress --set duration_s=0.5 --seed 1 " +
                       "--set vehicle.noise.enabled=false --out " + dir + "/quiet")
                .exit_code,
            0);
  const CommandResult r =
      runCommand(aerocosim() + " report" + runs + " " + dir + "/quiet --format svg --out " + dir + "/report");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // --format svg (or --vector svg): every figure also as SVG beside its PNG, linked under it.
  int svgs = 0;
  for (const auto& e : fs::directory_iterator(dir + "/report/plots"))
    if (e.path().extension() == ".png") {
      fs::path svg = e.path();
      svg.replace_extension(".svg");
      ASSERT_TRUE(fs::exists(svg)) << svg;
      EXPECT_NE(readText(svg.string()).find("<svg"), std::string::npos) << svg;
      EXPECT_NE(readText(dir + "/report/index.html").find("href=\"plots/" + svg.filename().string() + "\""),
                std::string::npos)
          << svg;
      ++svgs;
    }
  EXPECT_GT(svgs, 10);
  EXPECT_EQ(runCommand(aerocosim() + " report" + runs + " --vector eps --out " + dir + "/eps").exit_code, 2);
  EXPECT_EQ(runCommand(aerocosim() + " report" + runs + " --format eps --out " + dir + "/eps").exit_code, 2);
  const std::string page = readText(dir + "/report/index.html");
  EXPECT_NE(page.find("<h2>Envelopes over seeds: rc_tracking</h2>"), std::string::npos);
  EXPECT_NE(page.find("2 runs of one scenario that differ only in their seed (rc1 (RC), rc2 (RC))"), std::string::npos);
  for (const char* input : {"input u_t", "input u_r", "input tau"})
    EXPECT_NE(page.find(std::string("rc_tracking, 2 seeds, min-max band and mean: ") + input), std::string::npos)
        << input;
  EXPECT_EQ(page.find("Envelopes over seeds", page.find("Envelopes over seeds") + 1), std::string::npos)
      << "one group only";
  expectEveryImageFile(dir + "/report");
}

TEST(Report, OmniRunAndSweepEnvelopes) {
  const std::string dir = freshDir("report-omni-sweep");
  const std::string omni = shortInProcessRun(dir, "omni_pjd2", "1");
  const CommandResult r = runCommand(aerocosim() + " report " + omni + " --out " + dir + "/omni");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expectEveryImageFile(dir + "/omni");
  const std::string page = readText(dir + "/omni/index.html");
  for (const char* want :
       {"base position and its set-point", "attitude error", "Propeller tilt and thrust", "input f2 as applied",
        "final_position_error [m]", "no elastic joint", "Stroboscopic sketches", "Twist (the paper's Fig. 3)",
        "Pendula (the paper's Fig. 4)", "Actuator noise (the paper's Fig. 6)"})
    EXPECT_NE(page.find(want), std::string::npos) << want;

  const CommandResult sweep =
      runCommand(aerocosim() +
                 " sweep ec_tracking --vary duration_s=1 --vary vehicle.params.ke=8,12,20 --keep-logs "
                 "--no-progress --jobs 2 --out " +
                 dir + "/sweep");
  ASSERT_EQ(sweep.exit_code, 0) << sweep.output;
  const CommandResult s = runCommand(aerocosim() + " report " + dir + "/sweep --out " + dir + "/sweep-report");
  ASSERT_EQ(s.exit_code, 0) << s.output;
  expectEveryImageFile(dir + "/sweep-report");
  const std::string sp = readText(dir + "/sweep-report/index.html");
  EXPECT_NE(sp.find("Envelopes over the 3 points"), std::string::npos);
  // The elastic mode of each point: the stiffer the joint, the faster.
  std::vector<double> modes;
  const std::regex row(
      "<td class=l>point-00\\d</td><td class=l>elastic joint</td><td>([0-9.]+)</td><td class=l>controller");
  for (auto it = std::sregex_iterator(sp.begin(), sp.end(), row); it != std::sregex_iterator(); ++it)
    modes.push_back(std::stod((*it)[1]));
  ASSERT_EQ(modes.size(), 3u) << sp.substr(sp.find("Aliasing"), 2000);
  EXPECT_LT(modes[0], modes[1]);
  EXPECT_LT(modes[1], modes[2]);
  EXPECT_NE(sp.find("min-max band and mean: x of the joint P_M"), std::string::npos);
  EXPECT_NE(readText(dir + "/sweep-report/plots/plots.gp").find("filledcurves"), std::string::npos);

  // A sweep that kept no logs: the page with its tables, no envelope, and exit 1 saying why.
  ASSERT_EQ(runCommand(aerocosim() + " sweep ec_tracking --vary duration_s=0.2 --seeds 2 --no-progress --out " + dir +
                       "/nologs")
                .exit_code,
            0);
  const CommandResult nologs = runCommand(aerocosim() + " report " + dir + "/nologs --out " + dir + "/nologs-report");
  EXPECT_EQ(nologs.exit_code, 1) << nologs.output;
  EXPECT_NE(nologs.output.find("--keep-logs"), std::string::npos) << nologs.output;
  EXPECT_NE(readText(dir + "/nologs-report/index.html").find("No point kept its log"), std::string::npos);

  // Without logs but over a key varied in numbers: each headline metric against it (mean and
  // standard deviation over the seeds) is something to plot: exit 0, saying the envelopes are missing.
  ASSERT_EQ(runCommand(aerocosim() + " sweep ec_tracking --vary vehicle.params.ke=8,20 --seeds 2 " +
                       "--set duration_s=0.5 --no-progress --out " + dir + "/ke")
                .exit_code,
            0);
  const CommandResult ke = runCommand(aerocosim() + " report " + dir + "/ke --out " + dir + "/ke-report");
  EXPECT_EQ(ke.exit_code, 0) << ke.output;
  EXPECT_NE(ke.output.find("no envelope"), std::string::npos) << ke.output;
  const std::string kp = readText(dir + "/ke-report/index.html");
  for (const char* metric : {"rms_p_m[m]", "max_p_m[m]", "rms_theta12[rad]"})
    EXPECT_NE(kp.find(std::string("ke: ") + metric + " against vehicle.params.ke (mean +- std over the seeds)"),
              std::string::npos)
        << metric;
  EXPECT_NE(readText(dir + "/ke-report/plots/plots.gp").find("with yerrorlines"), std::string::npos);
  expectEveryImageFile(dir + "/ke-report");
  EXPECT_EQ(readText(dir + "/ke-report/plots/plots.gp").find("\nset logscale x"), std::string::npos)
      << "8 to 20: linear";
  // A rate varied over decades is drawn on a log axis; a split controller's reference age is a
  // headline metric, plotted against it.
  ASSERT_EQ(runCommand(aerocosim() + " sweep rc_tracking_split --vary rates.reference_hz=10,100,500 " +
                       "--set duration_s=0.5 --no-progress --out " + dir + "/rate")
                .exit_code,
            0);
  ASSERT_EQ(runCommand(aerocosim() + " report " + dir + "/rate --out " + dir + "/rate-report").exit_code, 0);
  EXPECT_NE(readText(dir + "/rate-report/plots/plots.gp").find("\nset logscale x"), std::string::npos);
  EXPECT_NE(readText(dir + "/rate-report/index.html").find("rate: reference_age_mean[ms] against rates.reference_hz"),
            std::string::npos);
  expectEveryImageFile(dir + "/rate-report");

  // Bad input: mixed vehicles, not a run, an output directory in use; nothing written.
  const CommandResult mixed =
      runCommand(aerocosim() + " report " + omni + " " + dir + "/sweep/point-000/run --out " + dir + "/mixed");
  EXPECT_EQ(mixed.exit_code, 2) << mixed.output;
  EXPECT_NE(mixed.output.find("one vehicle"), std::string::npos) << mixed.output;
  const CommandResult nothing = runCommand(aerocosim() + " report " + dir + " --out " + dir + "/x");
  EXPECT_EQ(nothing.exit_code, 2) << nothing.output;
  EXPECT_NE(nothing.output.find("neither a run directory"), std::string::npos) << nothing.output;
  const CommandResult used = runCommand(aerocosim() + " report " + omni + " --out " + dir + "/omni");
  EXPECT_EQ(used.exit_code, 2) << used.output;
}

}  // namespace
}  // namespace aerocosim::testing
