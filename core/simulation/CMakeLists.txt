# Sources of core/simulation are added here with target_sources(uscal_core PRIVATE ...).
target_sources(uscal_core PRIVATE
  simulation_options.cpp
  probe_model.cpp
  phantom_model.cpp
  advice_following_operator.cpp
  frame_simulator.cpp
  scan_trajectory.cpp
  tracker_noise.cpp
  bscan_renderer.cpp
  simulator.cpp
  truth_json.cpp
  demo_scans.cpp
  contact_sheet.cpp
  stylus_landmarks.cpp)
