# Sources of core/calibration are added here with target_sources(uscal_core PRIVATE ...).
target_sources(uscal_core PRIVATE
  calibrate.cpp
  calibration_data.cpp
  calibration_model.cpp
  calibration_options.cpp
  calibration_report.cpp
  cost_functions.cpp
  detmer_solver.cpp
  identifiability.cpp
  linear_least_squares.cpp
  observations.cpp
  pivot_calibration.cpp
  pivot_estimator.cpp
  plane_estimator.cpp
  point_target_estimator.cpp
  pointer_estimator.cpp
  refinement.cpp
  wire_phantom_estimator.cpp
  n_wire_geometry.cpp
  n_wire_calibration.cpp
  landmark_registration.cpp)
