#include "tools/live/java_tool.h"

#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <iostream>

#include "tools/run/launcher.h"

namespace aerocosim {

std::string typesJarPath() { return executableDir() + "/../share/aerocosim/aerocosim_types.jar"; }

int execJava(const std::vector<std::string>& classpath, const std::string& main_class,
             const std::vector<std::string>& args, const std::string& command) {
  // Both tools are windows: without a display Java dies with a HeadlessException trace.
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((!display || !*display) && (!wayland || !*wayland)) {
    std::cerr << command
              << ": no display (DISPLAY is not set), and this is a window; run it on a desktop, over ssh -X, "
                 "or under xvfb-run (or serve the bus to Foxglove: `aerocosim foxglove`)"
              << std::endl;
    return 2;
  }
  std::string cp;
  for (const auto& entry : classpath) cp += (cp.empty() ? "" : ":") + entry;
  std::vector<std::string> all = {"java", "-cp", cp, main_class};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& s : all) argv.push_back(s.data());
  argv.push_back(nullptr);
  execvp("java", argv.data());
  std::cerr << command << ": cannot start java: " << std::strerror(errno) << " (install default-jre-headless)"
            << std::endl;
  return 1;
}

}  // namespace aerocosim
