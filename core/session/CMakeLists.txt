# Sources of core/session are added here with target_sources(uscal_core PRIVATE ...).
target_sources(uscal_core PRIVATE
  batch_job_component.cpp
  calibration_scene.cpp
  calibration_session_component.cpp
  machine_diagrams.cpp
  roi_shape.cpp
  session_document.cpp
  session_file.cpp)
