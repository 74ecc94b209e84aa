// SPDX-License-Identifier: GPL-3.0-or-later
// JSON for what the tool and the Python module write (reports, comparisons): nlohmann-json's
// ordered objects, so that keys come out in the order they were added, printed with two-space
// indents. Non-finite numbers print as null, and text that is not UTF-8 is replaced rather than
// thrown at, so printing a report never fails.
#ifndef VARIMP_JSON_H
#define VARIMP_JSON_H

#include <nlohmann/json.hpp>

#include <string>

namespace varimp {

typedef nlohmann::ordered_json Json;

inline std::string json_text(const Json& j, int indent = 2) { return j.dump(indent, ' ', false, Json::error_handler_t::replace); }

} // namespace varimp

#endif
