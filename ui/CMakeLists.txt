# uscal_ui: Qt6 widgets and view models; the only layer that touches Qt widgets and VTK.
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets OpenGLWidgets Charts)
# Only the VTK modules the 3-D view uses; never GUISupportQt (Qt5 on Debian, vtk-qt6.md).
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel RenderingCore
  RenderingOpenGL2 InteractionStyle)
set(CMAKE_AUTOMOC ON)
add_library(uscal_ui STATIC
  annotation_demo.cpp
  annotation_panel.cpp
  annotation_view.cpp
  annotation_workspace.cpp
  calibrate_panel.cpp
  data_source_widget.cpp
  demo_workflow.cpp
  detection_overlay.cpp
  evaluation_controller.cpp
  evaluation_panel.cpp
  export_panel.cpp
  frame_browser_widget.cpp
  frame_review_widget.cpp
  frame_status_strip.cpp
  histogram_chart_widget.cpp
  image_view.cpp
  line_detector_panel.cpp
  live_controller.cpp
  live_source_form.cpp
  live_view_widget.cpp
  log_panel.cpp
  main_window.cpp
  pivot_panel.cpp
  qt_job_runner.cpp
  residual_list_widget.cpp
  residual_chart_widget.cpp
  results_panel.cpp
  roi_editor.cpp
  scene3d_widget.cpp
  send_to_slicer_widget.cpp
  session_controller.cpp
  surface_format.cpp
)
target_link_libraries(uscal_ui PUBLIC uscal_core uscal_devices Qt6::Widgets Qt6::OpenGLWidgets
  Qt6::Charts PRIVATE ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS uscal_ui MODULES ${VTK_LIBRARIES})
uscal_target_warnings(uscal_ui)
