#pragma once
/// @file
/// `aerocosim animate RUN... --out DIR`: a self-contained HTML page that plays the runs' motion
/// against sim time, side by side (docs/report.md, "Animation"). Each frame is the vehicle as its
/// package draws it (LogTabulator::sketch: the PVTOL body, arm and a thrown object in flight; the
/// omni base, links and propeller axes), at `fps` frames per sim second; three.js (from npm,
/// installed into the build by CMake) and the player are put into the page itself.

#include <string>
#include <vector>

namespace aerocosim {

struct AnimationOptions {
  std::vector<std::string> runs;  ///< run directories
  std::string out_dir;            ///< new or empty; index.html goes there
  double fps = 50.0;              ///< frames per second of sim time
  std::string web_dir;            ///< where three.min.js and player.js are (default: beside the executable)
};

/// Writes OUT/index.html. Exit code: 0 written; 1 a log is unreadable or incomplete (what was
/// logged is drawn); 2 bad input or the web files are missing (nothing written).
int animateCommand(const AnimationOptions& o);

}  // namespace aerocosim
