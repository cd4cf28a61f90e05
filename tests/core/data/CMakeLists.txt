uscal_add_gtest(core_data_tests LABELS unit SOURCES
  gray_image_test.cpp
  tracked_frame_test.cpp)
