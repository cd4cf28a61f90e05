uscal_add_gtest(core_session_tests LABELS unit LIBS uscal_demo_files SOURCES
  annotation_session_test.cpp
  annotation_test.cpp
  batch_job_component_test.cpp
  calibration_session_component_test.cpp
  evaluation_component_test.cpp
  live_calibration_component_test.cpp
  live_coverage_test.cpp
  live_needs_sweep_test.cpp
  live_point_calibration_test.cpp
  pivot_calibration_component_test.cpp
  previous_session_test.cpp
  machine_diagrams_test.cpp
  n_wire_session_test.cpp
  live_run_marker_test.cpp
  roi_shape_test.cpp
  roi_text_test.cpp
  session_file_test.cpp
  session_machine_test.cpp)

# Every request in every state for every phantom: about 20 s per phantom.
uscal_add_gtest(core_session_acceptance_tests LABELS slow SOURCES request_acceptance_test.cpp)

# Live calibration against the simulator's truth, ten seeds per plane phantom: about a
# minute and a half.
uscal_add_gtest(core_live_calibration_slow_tests LABELS slow SOURCES
  live_calibration_truth_test.cpp)
