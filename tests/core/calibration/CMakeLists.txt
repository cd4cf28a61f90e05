uscal_add_gtest(core_calibration_tests LABELS unit SOURCES
  simulated_observations.cpp
  calibration_cases.cpp
  calibrate_test.cpp
  calibrate_cli_test.cpp
  closed_form_test.cpp
  cost_functions_test.cpp
  pivot_test.cpp
  landmark_registration_test.cpp
  register_phantom_cli_test.cpp
  motion_advice_test.cpp
  n_wire_estimate_pose_test.cpp
  precision_honesty_test.cpp

  report_json_infinity_test.cpp)
# calibrate_cli_test.cpp runs the built CLI.
add_dependencies(core_calibration_tests uscal)

# The long sweeps of issue 4's "Must show": many seeds per method.
uscal_add_gtest(core_calibration_slow_tests LABELS slow SOURCES
  simulated_observations.cpp
  calibration_cases.cpp
  calibrate_sweep_test.cpp)
