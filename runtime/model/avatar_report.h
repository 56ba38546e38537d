// What an avatar is made of, for people (text) and programs (JSON): its parts, meshes with their
// vertex and triangle counts, regions, landmarks, materials, units, bounds and rig. `avatara
// info` prints these; the editor shows the same facts.
#pragma once

#include <string>

namespace avatara::model {

struct Avatar;

std::string avatarReportText(const Avatar& avatar);
std::string avatarReportJson(const Avatar& avatar);

}  // namespace avatara::model
