uscal_add_gtest(core_geometry_tests LABELS unit SOURCES
  fixed_angles_test.cpp
  probe_from_image_test.cpp
  frames_test.cpp
  pose_interpolation_test.cpp
  calibration_straightening_test.cpp)
