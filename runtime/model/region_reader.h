// Reads the vertex-selecting shapes of a region from XML: shapes directly inside an element
// (intersected), or <include>/<exclude> groups. Shared by avatar descriptions and muscle
// layouts; see docs/avatar-description.md for the shapes.
#pragma once

#include <cstddef>

#include "runtime/core/xml_file.h"
#include "runtime/model/region.h"

namespace avatara::model {

// Other children than shapes and groups are errors; vertex ids must be below vertexCount.
Result<RegionDefinition> readRegionDefinition(const XmlFile& xml, pugi::xml_node node, std::size_t vertexCount);

}  // namespace avatara::model
