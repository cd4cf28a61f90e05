uscal_add_gtest(core_robust_tests LABELS unit SOURCES
  ransac_test.cpp)
