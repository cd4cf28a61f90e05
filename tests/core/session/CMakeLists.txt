uscal_add_gtest(core_session_tests LABELS unit SOURCES
  annotation_session_test.cpp
  annotation_test.cpp
  batch_job_component_test.cpp
  calibration_session_component_test.cpp
  evaluation_component_test.cpp
  pivot_calibration_component_test.cpp
  machine_diagrams_test.cpp
  roi_shape_test.cpp
  session_file_test.cpp
  session_machine_test.cpp)
