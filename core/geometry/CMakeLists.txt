target_sources(uscal_core PRIVATE frames.cpp fixed_angles.cpp probe_from_image.cpp
  calibration_straightening.cpp
  pose_interpolation.cpp)
