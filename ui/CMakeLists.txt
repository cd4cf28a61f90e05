# uscal_ui: Qt6 widgets and view models; the only layer that touches Qt widgets and VTK.
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets OpenGLWidgets Charts)
# Only the VTK modules the 3-D view uses; never GUISupportQt (Qt5 on Debian, vtk-qt6.md).
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel RenderingCore
  RenderingOpenGL2 InteractionStyle)
set(CMAKE_AUTOMOC ON)
add_library(uscal_ui STATIC
  annotation_panel.cpp
  annotation_view.cpp
  annotation_workspace.cpp
  calibrate_panel.cpp
  coverage_bars_widget.cpp
  data_source_widget.cpp
  detection_overlay.cpp
  elided_label.cpp
  evaluation_controller.cpp
  evaluation_panel.cpp
  export_panel.cpp
  frame_browser_widget.cpp
  frame_review_widget.cpp
  frame_status_strip.cpp
  gray_image_renderer.cpp
  histogram_chart_widget.cpp
  image_view.cpp
  job_progress_bar.cpp
  line_detector_panel.cpp
  live_calibration_controller.cpp
  live_calibration_panel.cpp
  live_controller.cpp
  live_point_overlay.cpp
  live_source_form.cpp
  live_view_widget.cpp
  log_panel.cpp
  main_window.cpp
  next_step_text.cpp
  pivot_panel.cpp
  precision_chart_widget.cpp
  qt_job_runner.cpp
  recent_sessions.cpp
  recording_review.cpp
  residual_list_widget.cpp
  residual_chart_widget.cpp
  results_panel.cpp
  roi_editor.cpp
  roi_numbers_widget.cpp
  scene3d_page.cpp
  scene3d_widget.cpp
  send_to_slicer_widget.cpp
  session_controller.cpp
  session_keeper.cpp
  session_menu.cpp
  surface_format.cpp
)
# uscal_demo_files: for demo_workflow.cpp, the screenshot driver, until it leaves ui/.
target_link_libraries(uscal_ui PUBLIC uscal_core uscal_devices uscal_demo_files
  Qt6::Widgets Qt6::OpenGLWidgets
  Qt6::Charts PRIVATE ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS uscal_ui MODULES ${VTK_LIBRARIES})
uscal_target_warnings(uscal_ui)
