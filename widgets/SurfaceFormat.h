#pragma once

namespace hbf::gui {

// Debian's OpenSceneGraph draws with fixed-function OpenGL, so every GL context needs a
// compatibility profile and a 24-bit depth buffer. Must be called before the QApplication exists.
void installDefaultSurfaceFormat();

}  // namespace hbf::gui
