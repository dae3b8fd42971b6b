#include "tools/cli/command.h"

#include <iostream>
#include <stdexcept>

namespace aerocosim {

std::string commandPath(const CLI::App& app) {
  std::string path = app.get_name();
  for (const CLI::App* p = app.get_parent(); p; p = p->get_parent())
    path = (p->get_parent() ? p->get_name() : std::string("aerocosim")) + " " + path;
  return path;
}

int runCommandGuarded(const Command& command) {
  try {
    return command.run();
  } catch (const std::invalid_argument& e) {
    std::cerr << commandPath(*command.app) << ": " << e.what() << std::endl;
    return command.bad_input_exit;
  } catch (const std::exception& e) {
    std::cerr << commandPath(*command.app) << ": " << e.what() << std::endl;
    return command.failure_exit;
  }
}

}  // namespace aerocosim
