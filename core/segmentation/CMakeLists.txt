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
  point_target_scoring.cpp
  frame_pipeline.cpp
  wire_dot_finder.cpp
  n_wire_labeler.cpp
  wire_segmenter.cpp
  wire_segmentation_job.cpp
  overlay_drawing.cpp
  wire_overlay.cpp
  wire_phantom_setup.cpp
  wire_recording_segmentation.cpp)
