# Sources of core/segmentation are added here with target_sources(uscal_core PRIVATE ...).
target_sources(uscal_core PRIVATE
  region_of_interest.cpp
  scan_line_edge_finder.cpp
  line_estimator.cpp
  line_detector_options.cpp
  line_detection.cpp
  pair_line_search.cpp
  line_detector.cpp
  line_overlay.cpp
  line_detection_job.cpp
  point_target_detector.cpp
  line_detection_scoring.cpp
  point_target_scoring.cpp)
