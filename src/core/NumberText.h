// The one number grammar of scene files, --set values and plugin settings: YAML 1.2's core schema,
// less what YAML 1.1 readers (PyYAML, which the tools use on a result's stored scene) would read
// differently, so a value means the same to grit and to every tool.
#pragma once

#include "core/Types.h"

#include <string>

namespace grit
{

/// Reals: [-+]? digits [. digits] [e [-+] digits] (or [-+]? . digits ...), or a 0x hex integer.
/// Refused (false), with the reason in `why`: a leading zero (010: 10 in YAML 1.2, octal 8 in 1.1),
/// 0o octal (text in YAML 1.1), C hex floats (0x1p-10), .inf and .nan, values beyond double range,
/// and values below its smallest normal (2.2e-308) other than 0.
bool ParseNumberText(const std::string& text, Real& out, std::string* why = nullptr);
/// Integers: [-+]? digits, or [-+]? 0x hex; the same refusals, and none that overflows a long.
bool ParseIntegerText(const std::string& text, long& out, std::string* why = nullptr);

} // namespace grit
