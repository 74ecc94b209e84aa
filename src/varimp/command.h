// SPDX-License-Identifier: GPL-3.0-or-later
// The varimp command registry: each command lives in its own cmd_*.cpp and registers itself here.
#ifndef VARIMP_COMMAND_H
#define VARIMP_COMMAND_H

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace varimp {

struct Command
{
  std::string synopsis;  ///< one or more lines for `varimp --help`
  std::function<int(const std::vector<std::string>&)> run;  ///< the arguments after the command name
};

inline std::map<std::string, Command>& commands()
{
  static std::map<std::string, Command> registry;
  return registry;
}

/// `static Register_command r("name", {synopsis, run});` in a command's source file.
struct Register_command
{
  Register_command(const std::string& name, Command c) { commands()[name] = std::move(c); }
};

} // namespace varimp

#endif
