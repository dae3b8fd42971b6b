#include "tools/live/live_commands.h"

#include <iostream>
#include <memory>

#include "cosim/process_main.h"
#include "tools/live/foxglove_bridge.h"
#include "tools/live/java_tool.h"
#include "tools/live/replay.h"

namespace aerocosim {
namespace {

void registerSpy(CLI::App& app, Commands& commands) {
  auto url = std::make_shared<std::string>();
  auto* cmd = app.add_subcommand("spy", "lcm-spy with every aerocosim channel decoded");
  cmd->add_option("--lcm-url", *url, "LCM URL to watch");
  commands.push_back({cmd, [url] {
                        std::vector<std::string> args;
                        if (!url->empty()) args = {"--lcm-url", *url};
                        return execJava({"/usr/share/java/lcm.jar", "/usr/share/java/jchart2d.jar", typesJarPath()},
                                        "lcm.spy.Spy", args, "aerocosim spy");
                      }});
}

void registerReplay(CLI::App& app, Commands& commands) {
  auto o = std::make_shared<ReplayOptions>();
  auto* cmd = app.add_subcommand("replay",
                                 "publish a run's log back onto the bus, with its timing (for lcm-spy, "
                                 "or to drive a component from logged data)");
  cmd->add_option("dir", o->run_dir, "run directory (or a .lcm file)")->required();
  cmd->add_option("--speed", o->speed,
                  "times the run's simulated pace (the log's time stamps); 0: as fast "
                  "as possible")
      ->check(finiteNonNegative())
      ->capture_default_str();
  cmd->add_option("--channels", o->channels,
                  "only channels whose whole name matches this regular expression, "
                  "e.g. 'PLANT_STATE|SENSOR_.*'");
  cmd->add_option("--lcm-url", o->lcm_url,
                  std::string("LCM URL to publish on (default ") + kDefaultLcmUrl + ": this host only)");
  cmd->add_flag("--allow-routed", o->allow_routed,
                "accept a udpm ttl above 1 (routers may forward the replay "
                "beyond this link)");
  cmd->add_option("--foxglove", o->foxglove_port,
                  "also serve the replay to Foxglove on ws://127.0.0.1:PORT (`aerocosim foxglove`, ending with it)")
      ->check(CLI::Range(1, 65535));
  cmd->footer(
      "Never off the host by default: memq:// is refused (no other process would hear it), udpm ttl=1\n"
      "reaches this link's hosts (said once), ttl>1 needs --allow-routed, tcpq only to loopback.\n"
      "Exit 0: replayed; 1: the log could not be read or no channel matched; 2: bad input; 130/143: stopped.");
  commands.push_back({cmd, [o] { return replayCommand(*o); }});
}

void registerLogplayerGui(CLI::App& app, Commands& commands) {
  struct Options {
    std::string dir, url, channels;
    bool paused = false, allow_routed = false;
  };
  auto o = std::make_shared<Options>();
  auto* cmd =
      app.add_subcommand("logplayer-gui", "lcm-logplayer-gui on a run's log (Debian's wrapper dies on Java 17)");
  cmd->add_option("dir", o->dir, "run directory (or a .lcm file)")->required();
  cmd->add_option("--lcm-url", o->url, std::string("LCM URL to play onto (default ") + kDefaultLcmUrl + ")");
  cmd->add_option("--channels", o->channels, "play only channels matching this regular expression");
  cmd->add_flag("--paused", o->paused, "start paused");
  cmd->add_flag("--allow-routed", o->allow_routed, "accept a udpm ttl above 1");
  commands.push_back({cmd, [o] {
                        const std::string url = o->url.empty() ? kDefaultLcmUrl : o->url;
                        if (const std::string why = replayUrlProblem(url, o->allow_routed); !why.empty()) {
                          std::cerr << "aerocosim logplayer-gui: --lcm-url " << url << ": " << why << std::endl;
                          return 2;
                        }
                        const std::string log = replaySourceLog(o->dir);
                        if (log.empty()) {
                          std::cerr << "aerocosim logplayer-gui: " << o->dir
                                    << ": no log here (give a run directory or a .lcm file)" << std::endl;
                          return 2;
                        }
                        // "--lcm-url URL" as two words: LogPlayer's option parser cuts "--lcm-url=URL" at
                        // the URL's own '=' ("?ttl=0" becomes "?ttl", silently the default).
                        std::vector<std::string> args = {"--lcm-url", url};
                        if (o->paused) args.push_back("--paused");
                        if (!o->channels.empty()) args.insert(args.end(), {"--filter", o->channels, "--invert-filter"});
                        args.push_back(log);
                        return execJava({"/usr/share/java/lcm.jar"}, "lcm.logging.LogPlayer", args,
                                        "aerocosim logplayer-gui");
                      }});
}

void registerFoxglove(CLI::App& app, Commands& commands) {
  auto o = std::make_shared<FoxgloveBridgeOptions>();
  auto* cmd = app.add_subcommand(
      "foxglove", "serve the bus to Foxglove live (Foxglove WebSocket protocol: JSON, named fields, sim time)");
  cmd->add_option("--port", o->port, "port on 127.0.0.1 to serve (default 8765)")->capture_default_str();
  cmd->add_option("--lcm-url", o->lcm_url, std::string("LCM URL to listen on (default ") + kDefaultLcmUrl + ")");
  cmd->add_option("--idle-stop", o->idle_stop_s,
                  "stop after this many seconds without a message, once one came (default 0: never)")
      ->check(finiteNonNegative());
  cmd->add_option("--lcm-netns", o->lcm_netns,
                  "serve the bus of this network namespace (/run/netns/NAME), the WebSocket in ours (root; as "
                  "`run --netns --foxglove` does)");
  cmd->footer(
      "In Foxglove: Open connection, Foxglove WebSocket, ws://127.0.0.1:PORT. Every channel is advertised\n"
      "with a JSON Schema of its fields (units from the message definitions; PLANT_STATE named by the run's\n"
      "RUN_META); the clock is the simulation time; SCENE (foxglove.SceneUpdate) draws the vehicle in the 3D\n"
      "panel. Exit 0: stopped (SIGINT / SIGTERM, or --idle-stop); 2: the port or the URL cannot be opened.");
  commands.push_back({cmd, [o] { return foxgloveBridgeCommand(*o); }});
}

}  // namespace

void registerLiveCommands(CLI::App& app, Commands& commands) {
  registerFoxglove(app, commands);
  registerSpy(app, commands);
  registerReplay(app, commands);
  registerLogplayerGui(app, commands);
}

}  // namespace aerocosim
