// What every process that shows editor widgets does before creating its QApplication: an
// OpenGL 3.3 core default surface (the renderer's shaders need it), and contexts shared between
// GL widgets, so that a viewport moved into a dock keeps working.
#pragma once

namespace avatara::editor {

void prepareApplication();

}  // namespace avatara::editor
