#pragma once
// How the demo drivers reach the window's widgets: by object name, as the GUI tests do (the
// window hands out no widgets, issue 16). A missing name is a programming error here.
#include <QWidget>
#include <cstdio>
#include <cstdlib>

#include "ui/main_window.h"

namespace uscal::ui {

template <typename Widget>
Widget* WindowPart(MainWindow* window, const char* name) {
  auto* part = window->findChild<Widget*>(name);
  if (part == nullptr) {
    std::fprintf(stderr, "uscal-studio: the window has no '%s'\n", name);
    std::abort();
  }
  return part;
}

}  // namespace uscal::ui
