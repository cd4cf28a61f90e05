# Sources of core/session are added here with target_sources(uscal_core PRIVATE ...).
target_sources(uscal_core PRIVATE
  annotated_points.cpp
  annotation_history.cpp
  batch_job_component.cpp
  calibration_scene.cpp
  calibration_session_component.cpp
  calibration_session_loading.cpp
  calibration_step.cpp
  coalesced_job.cpp
  evaluation_component.cpp
  frame_annotation.cpp
  pivot_calibration_component.cpp
  plane_workflow_component.cpp
  point_target_background.cpp
  point_target_workflow_component.cpp
  machine_diagrams.cpp
  n_wire_session.cpp
  point_target_segmentation.cpp
  roi_shape.cpp
  session_context.cpp
  session_document.cpp
  session_file.cpp
  session_json_parts.cpp
  session_machine.cpp)
