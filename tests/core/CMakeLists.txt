# One test executable per core/ subfolder.
uscal_add_gtest(core_geometry_tests LABELS unit SOURCES
  geometry/fixed_angles_test.cpp
  geometry/probe_from_image_test.cpp
  geometry/frames_test.cpp)
