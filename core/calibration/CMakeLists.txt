# Sources of core/calibration are added here with target_sources(uscal_core PRIVATE ...).
