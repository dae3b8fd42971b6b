#include "tools/animate/animate_command.h"

#include <memory>

#include "tools/animate/animation.h"

namespace aerocosim {

void registerAnimateCommand(CLI::App& app, Commands& commands) {
  auto o = std::make_shared<AnimationOptions>();
  auto* cmd = app.add_subcommand(
      "animate", "an HTML page that plays runs' motion side by side against sim time (three.js): play, pause, scrub");
  cmd->add_option("runs", o->runs, "run directories (of one vehicle), drawn side by side at one scale")->required();
  cmd->add_option("--out", o->out_dir, "directory to write index.html into (new or empty)")->required();
  cmd->add_option("--fps", o->fps, "frames per second of sim time (default 50)");
  cmd->footer(
      "Open DIR/index.html in a browser; it holds three.js, the player and the frames (nothing is fetched).\n"
      "DIR/index.html#t=1.5 opens it paused at 1.5 s. Exit 0: written; 1: a log is unreadable or incomplete\n"
      "(drawn as logged); 2: bad input or the build has no three.js (nothing written).");
  commands.push_back({cmd, [o] { return animateCommand(*o); }});
}

}  // namespace aerocosim
