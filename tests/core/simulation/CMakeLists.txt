uscal_add_gtest(core_simulation_tests LABELS unit SOURCES
  advice_following_operator_test.cpp
  operator_protocol_test.cpp
  simulation_options_test.cpp
  simulator_geometry_test.cpp
  tracker_noise_test.cpp
  simulator_determinism_test.cpp
  truth_json_test.cpp
  bscan_renderer_test.cpp
  phantom_resources_test.cpp)
