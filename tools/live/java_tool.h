#pragma once
/// @file
/// LCM's Java tools (lcm-spy, lcm-logplayer-gui) started directly: Debian's wrapper scripts
/// pass -Xincgc, which Java 17 refuses ("Unrecognized VM option"), so they die at start.

#include <string>
#include <vector>

namespace aerocosim {

/// The jar of the aerocosim Java types (lcmtypes/), beside this build's or install's bin/.
std::string typesJarPath();

/// Replaces this process with `java -cp CLASSPATH MAIN_CLASS ARGS...` (classpath entries
/// joined by ':'). Returns only when there is no display to open a window on (exit code 2) or
/// java cannot be started (1), having said so on stderr as `command`.
int execJava(const std::vector<std::string>& classpath, const std::string& main_class,
             const std::vector<std::string>& args, const std::string& command);

}  // namespace aerocosim
