// gtest main for the GUI tests: a QApplication must exist before any widget, with the
// OpenGL format set before it (vtk-qt6.md). Run under a display (xvfb-run in scripts/test.sh).
#include <gtest/gtest.h>

#include <QApplication>

#include "ui/surface_format.h"

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  // ctest's test discovery only lists the tests: it needs no display.
  if (::testing::GTEST_FLAG(list_tests)) return RUN_ALL_TESTS();
  uscal::ui::SetDefaultSurfaceFormat();
  QApplication application(argc, argv);
  return RUN_ALL_TESTS();
}
