// SPDX-License-Identifier: GPL-3.0-or-later
// Writing an output file so that nothing half-written is ever left behind: write to a temporary
// beside the target, then rename it into place.
#ifndef VARIMP_OUTPUT_FILE_H
#define VARIMP_OUTPUT_FILE_H

#include <CGAL/Variational_implicit_3/exceptions.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <functional>
#include <string>
#include <unistd.h>

namespace varimp {

/// Refuses, before any work is done, an output `path` that could not be written at the end: its
/// folder missing or not a folder, the path itself a folder, or the folder not writable (tried by
/// creating and removing a probe file: permissions alone do not tell, for root or on a read-only
/// file system). `what` names the output in the message ("the model", "the report").
/// \throws CGAL::Variational_implicit_3::IO_error
inline void check_output_path(const std::string& path, const std::string& what)
{
  namespace fs = std::filesystem;
  auto refuse = [&](const std::string& why) {
    throw CGAL::Variational_implicit_3::IO_error("cannot write " + what + " '" + path + "': " + why);
  };
  std::error_code ec;
  if(path.empty()) refuse("no file name");
  if(fs::is_directory(path, ec)) refuse("it is a folder");
  fs::path folder = fs::path(path).parent_path();
  if(folder.empty()) folder = ".";
  if(!fs::is_directory(folder, ec))
    refuse(fs::exists(folder, ec) ? "'" + folder.string() + "' is not a folder" : "folder '" + folder.string() + "' does not exist");
  const std::string probe = (folder / (".varimp-probe-" + std::to_string(::getpid()))).string();
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
  if(fd < 0) refuse("folder '" + folder.string() + "' is not writable (" + std::strerror(errno) + ")");
  ::close(fd);
  ::unlink(probe.c_str());
}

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
