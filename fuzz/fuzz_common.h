// SPDX-License-Identifier: GPL-3.0-or-later
// What the harnesses share: the rule that bad input may only end in the package's documented
// exceptions, and a scratch file for readers that take a path.
//
// An input a harness rejects with a documented exception (CGAL::Variational_implicit_3::Error and its
// kinds) is fine: the tool turns it into one line on stderr. Anything else escaping (std::bad_alloc,
// std::length_error, a CGAL assertion, ...) reaches std::terminate and libFuzzer reports it as a crash,
// as it does every sanitizer report.
#ifndef VARIMP_FUZZ_COMMON_H
#define VARIMP_FUZZ_COMMON_H

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <unistd.h>

namespace varimp_fuzz {

/// A file in the temporary folder, one per process and extension (libFuzzer's -jobs/-workers run
/// several processes at once), overwritten by each input and removed at exit.
class Scratch_file
{
public:
  explicit Scratch_file(const std::string& extension)
  {
    const char* dir = std::getenv("TMPDIR");
    path_ = std::string(dir && *dir ? dir : "/tmp") + "/varimp-fuzz-" + std::to_string(::getpid()) + "." + extension;
  }
  ~Scratch_file() { std::remove(path_.c_str()); }
  Scratch_file(const Scratch_file&) = delete;
  Scratch_file& operator=(const Scratch_file&) = delete;

  /// Writes the bytes and returns the file's path.
  const std::string& write(const std::uint8_t* data, std::size_t size) const
  {
    std::ofstream os(path_, std::ios::binary | std::ios::trunc);
    os.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    os.close();
    if(!os) std::abort();  // the harness's own failure, not the reader's: stop loudly
    return path_;
  }

private:
  std::string path_;
};

} // namespace varimp_fuzz

#endif // VARIMP_FUZZ_COMMON_H
