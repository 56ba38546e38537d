// A labelled grid of pictures (expressions, visemes), for looking at many poses at once.
#pragma once

#include <string>
#include <vector>

#include "render/image.h"

namespace avatara::render {

struct SheetCell {
  Image image;
  std::string label;
};

// Cells of equal size in rows of `columns`, each with its label beneath, on the renderer's
// background; a title across the top when given.
Image composeContactSheet(const std::vector<SheetCell>& cells, int columns, const std::string& title = {});

}  // namespace avatara::render
