// --up and --unit: what a capture's skeleton is read with when its pose or size says otherwise
// than the file means (a figure captured lying down, a unit the legs' length cannot tell).
#pragma once

#include <string>

#include "apps/avatara/command_line.h"
#include "runtime/body/skeleton_mapping.h"

namespace avatara::cli {

inline const FlagSpec kUpFlag = {"up", "+x|-x|+y|-y|+z|-z", "the capture's up axis (default: read from its pose)"};
inline const FlagSpec kUnitFlag = {"unit", "m|dm|cm|mm|inch|METRES", "the capture's unit (default: read from its legs' length)"};

// The overrides the flags give, or a usage message.
inline Result<body::MappingOverrides> mappingOverrides(const Flags& flags) {
  body::MappingOverrides o;
  if (auto up = flags.get("up")) {
    const std::string& a = *up;
    if (a.size() != 2 || (a[0] != '+' && a[0] != '-') || a[1] < 'x' || a[1] > 'z')
      return Error{"--up must be +x, -x, +y, -y, +z or -z, got '" + a + "'"};
    glm::vec3 axis(0.0f);
    axis[a[1] - 'x'] = a[0] == '+' ? 1.0f : -1.0f;
    o.up = axis;
  }
  if (auto unit = flags.get("unit")) {
    const std::string& u = *unit;
    double metres = 0;
    if (u == "m") metres = 1;
    else if (u == "dm") metres = 0.1;
    else if (u == "cm") metres = 0.01;
    else if (u == "mm") metres = 0.001;
    else if (u == "inch" || u == "in") metres = 0.0254;
    else if (!parseNumber(u, metres) || metres <= 0 || metres > 1000)
      return Error{"--unit must be m, dm, cm, mm, inch or metres per unit, got '" + u + "'"};
    o.metresPerUnit = float(metres);
  }
  return o;
}

}  // namespace avatara::cli
