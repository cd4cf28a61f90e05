# GUI tests (label gui): they need a display, which scripts/test.sh provides by running the
# whole ctest under xvfb-run. gui_test_main.cpp creates the QApplication.
find_package(Qt6 6.4 REQUIRED COMPONENTS Test)
uscal_add_gtest(ui_tests LABELS gui RESOURCE_LOCK x_display SOURCES
  gui_test_main.cpp
  annotation_kill_test.cpp
  annotation_workflow_test.cpp
  detector_overlay_test.cpp
  invalid_request_test.cpp
  live_calibration_test.cpp
  live_display_test.cpp
  live_point_calibration_test.cpp
  live_view_test.cpp
  phantom_definition_test.cpp
  plus_n_wire_test.cpp
  suggestion_options_test.cpp
  pivot_evaluation_test.cpp
  plane_workflow_test.cpp
  roi_editing_test.cpp
  scene3d_widget_test.cpp
  studio_conveniences_test.cpp
  studio_layout_test.cpp
  studio_messages_test.cpp
  studio_session_test.cpp
  LIBS uscal_ui Qt6::Test)
# The workflow test runs the CLI on the same data.
add_dependencies(ui_tests uscal)
# The session test starts the studio itself (issue 18).
if(TARGET uscal-studio)
  add_dependencies(ui_tests uscal-studio)
endif()
