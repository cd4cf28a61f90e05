uscal_add_gtest(core_session_tests LABELS unit SOURCES
  batch_job_component_test.cpp
  calibration_session_component_test.cpp
  machine_diagrams_test.cpp
  roi_shape_test.cpp
  session_file_test.cpp
  session_machine_test.cpp)
