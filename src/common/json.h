// SPDX-License-Identifier: GPL-3.0-or-later
// A minimal JSON writer for the reports of the tool and the Python module (objects, arrays, numbers, strings, booleans).
#ifndef VARIMP_JSON_H
#define VARIMP_JSON_H

#include <cmath>
#include <ostream>
#include <sstream>
#include <string>

namespace varimp {

inline std::string json_string(const std::string& s)
{
  std::string out = "\"";
  for(char c : s) {
    if(c == '"' || c == '\\') { out += '\\'; out += c; }
    else if(c == '\n') out += "\\n";
    else if(static_cast<unsigned char>(c) < 0x20) out += ' ';
    else out += c;
  }
  return out + "\"";
}

inline std::string json_number(double v)
{
  if(!std::isfinite(v)) return "null";
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

} // namespace varimp

#endif
