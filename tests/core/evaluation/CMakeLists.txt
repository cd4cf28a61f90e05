uscal_add_gtest(core_evaluation_tests LABELS unit LIBS uscal_demo_files SOURCES
  sample_statistics_test.cpp
  normality_test_test.cpp
  calibration_precision_test.cpp
  reconstruction_precision_test.cpp
  reconstruction_accuracy_test.cpp
  distances_csv_test.cpp
  calibration_difference_test.cpp
  validation_test.cpp
  n_wire_validation_test.cpp
  n_wire_fcal_test.cpp
  html_report_test.cpp
  calibration_residual_map_test.cpp
  simulated_views_test.cpp
  prager_reproduction_test.cpp
  evaluate_cli_test.cpp
  evaluation_run_test.cpp)
# evaluate_cli_test.cpp runs the built CLI.
add_dependencies(core_evaluation_tests uscal)
