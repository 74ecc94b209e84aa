// SPDX-License-Identifier: GPL-3.0-or-later
// varimp: polygonal meshes to variational implicit surfaces, from the command line.
#include "cli.h"
#include "command.h"

#include <CGAL/Variational_implicit_3/exceptions.h>

#include <algorithm>
#include <exception>
#include <iostream>
#include <new>

namespace {

void print_help(std::ostream& os)
{
  os << "varimp: polygonal meshes to smooth variational implicit surfaces (Yngve & Turk 2002, on CGAL)\n\n"
        "Usage:\n";
  for(const auto& [name, command] : varimp::commands()) os << command.synopsis << "\n";
  os << "\nvarimp COMMAND --help prints that command's usage alone.\n"
        "Relative distances (tolerance, offset, facet sizes) are fractions of the input's bounding-box "
        "diagonal.\nMesh files: OFF, OBJ, PLY, STL. Every output is checked before the work starts.\n\n"
        "Exit codes:\n"
        "  0    done (a fit that stopped short of its tolerance but made a usable surface included)\n"
        "  1    bad input, unreadable or unwritable file, out of memory: one line on stderr says which\n"
        "  2    usage error\n"
        "  3    fit --require-convergence: the fit did not converge (its best model is written)\n"
        "  4    fit: the result encloses no volume (the model and report are written; the message says what to try)\n"
        "  130  fit interrupted by SIGINT, 143 by SIGTERM: the best function so far, its report and mesh are written\n"
        "       (a second signal, a quarter second or more after the first, ends it at once)\n";
}

} // namespace

int main(int argc, char** argv)
{
  std::vector<std::string> args(argv + 1, argv + argc);
  if(args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    print_help(args.empty() ? std::cerr : std::cout);
    return args.empty() ? 2 : 0;
  }
  auto it = varimp::commands().find(args[0]);
  if(it == varimp::commands().end()) {
    std::cerr << "varimp: unknown command '" << args[0] << "' (see varimp --help)\n";
    return 2;
  }
  // Every command answers --help (or -h) with its own usage, on stdout, and nothing else.
  if(std::any_of(args.begin() + 1, args.end(), [](const std::string& a) { return a == "--help" || a == "-h"; })) {
    std::cout << "usage:\n" << it->second.synopsis << "\n";
    return 0;
  }
  try {
    return it->second.run(std::vector<std::string>(args.begin() + 1, args.end()));
  } catch(const varimp::Usage_error& e) {
    std::cerr << "varimp " << args[0] << ": " << e.what() << "\nusage:\n" << it->second.synopsis << "\n";
    return 2;
  } catch(const CGAL::Variational_implicit_3::Error& e) {
    std::cerr << "varimp " << args[0] << ": " << e.what() << "\n";
    return 1;
  } catch(const std::bad_alloc&) {
    std::cerr << "varimp " << args[0] << ": out of memory\n";
    return 1;
  } catch(const std::exception& e) {
    std::cerr << "varimp " << args[0] << ": " << e.what() << "\n";
    return 1;
  }
}
