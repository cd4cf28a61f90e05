uscal_add_gtest(core_segmentation_tests LABELS unit SOURCES
  synthetic_images.cpp
  region_of_interest_test.cpp
  scan_line_edge_finder_test.cpp
  line_estimator_test.cpp
  line_detector_test.cpp
  line_detection_job_test.cpp
  line_overlay_test.cpp
  line_detector_water_tank_test.cpp)
