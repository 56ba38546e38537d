// A material's colour grade (Material::hue, ::saturation) as one matrix on sRGB values: what the
// renderer applies to a texture as it samples it, and what an export bakes into the image.
#pragma once

#include <glm/mat3x3.hpp>

namespace avatara::model {

// To YIQ, the chroma (I, Q) turned by the hue and scaled by the saturation, back to RGB. A
// positive hue turns red toward yellow, as on the colour wheel (the chroma plane's sense in YIQ
// is the wheel's reversed). The identity for hue 0, saturation 1.
glm::mat3 colourGrade(float hueDegrees, float saturation);

}  // namespace avatara::model
