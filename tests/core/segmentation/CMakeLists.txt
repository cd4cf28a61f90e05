uscal_add_gtest(core_segmentation_tests LABELS unit SOURCES
  synthetic_images.cpp
  region_of_interest_test.cpp
  scan_line_edge_finder_test.cpp
  line_estimator_test.cpp
  pair_line_search_test.cpp
  line_detector_test.cpp
  bounded_queue_test.cpp
  line_detection_job_test.cpp
  line_overlay_test.cpp
  line_detector_water_tank_test.cpp
  point_target_recording_test.cpp
  wire_segmenter_test.cpp
  wire_segmentation_fcal_test.cpp
  LIBS pugixml::pugixml)

# The detectors scored on simulated scans against the ground truth (about 12 s: many seeds).
uscal_add_gtest(core_segmentation_slow_tests LABELS slow SOURCES
  simulated_detection_test.cpp
  simulated_wire_segmentation_test.cpp)
