#pragma once
// The OpenGL format VTK needs (shared/docs/vtk-qt6.md): 3.2 core profile, 24-bit depth.
// Must be called before the QApplication exists (main() and the GUI test main).
namespace uscal::ui {

void SetDefaultSurfaceFormat();

}  // namespace uscal::ui
