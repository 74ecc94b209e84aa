// SPDX-License-Identifier: GPL-3.0-or-later
// Writing an output file so that nothing half-written is ever left behind: write to a temporary
// beside the target, then rename it into place.
#ifndef VARIMP_OUTPUT_FILE_H
#define VARIMP_OUTPUT_FILE_H

#include <CGAL/Variational_implicit_3/exceptions.h>

#include <cstdio>
#include <functional>
#include <string>
#include <unistd.h>

namespace varimp {

/// Calls `write(temporary_path)`, then renames the temporary onto `path`. The temporary keeps the
/// target's extension, so writers that choose a format by extension still work. On any exception
/// the temporary is removed and the exception propagates; `path` is untouched.
inline void write_atomically(const std::string& path, const std::function<void(const std::string&)>& write)
{
  const std::string::size_type slash = path.find_last_of('/');
  const std::string::size_type dot = path.find_last_of('.');
  const std::string ext = (dot != std::string::npos && (slash == std::string::npos || dot > slash))
                              ? path.substr(dot) : std::string();
  const std::string tmp = path + ".partial-" + std::to_string(::getpid()) + ext;
  try {
    write(tmp);
  } catch(...) {
    std::remove(tmp.c_str());
    throw;
  }
  if(std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw CGAL::Variational_implicit_3::IO_error("cannot write '" + path + "'");
  }
}

} // namespace varimp

#endif
