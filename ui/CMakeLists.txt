# uscal_ui: Qt6 widgets and view models; the only layer that touches Qt widgets and VTK.
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets)
set(CMAKE_AUTOMOC ON)
add_library(uscal_ui STATIC
  main_window.cpp
)
target_link_libraries(uscal_ui PUBLIC uscal_core uscal_devices Qt6::Widgets)
uscal_target_warnings(uscal_ui)
