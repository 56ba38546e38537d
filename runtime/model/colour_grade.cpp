#include "runtime/model/colour_grade.h"

#include <cmath>

#include <glm/trigonometric.hpp>

namespace avatara::model {

glm::mat3 colourGrade(float hueDegrees, float saturation) {
  if (hueDegrees == 0.0f && saturation == 1.0f) return glm::mat3(1.0f);
  const glm::mat3 toYiq = glm::transpose(glm::mat3(0.299f, 0.587f, 0.114f, 0.596f, -0.274f, -0.322f, 0.211f, -0.523f, 0.312f));
  const glm::mat3 toRgb = glm::transpose(glm::mat3(1.0f, 0.956f, 0.621f, 1.0f, -0.272f, -0.647f, 1.0f, -1.106f, 1.703f));
  const float a = -glm::radians(hueDegrees), c = saturation * std::cos(a), s = saturation * std::sin(a);
  const glm::mat3 turn = glm::transpose(glm::mat3(1.0f, 0.0f, 0.0f, 0.0f, c, -s, 0.0f, s, c));
  return toRgb * turn * toYiq;
}

}  // namespace avatara::model
