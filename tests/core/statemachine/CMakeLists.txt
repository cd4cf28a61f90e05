uscal_add_gtest(core_statemachine_tests LABELS unit SOURCES
  state_machine_test.cpp)
