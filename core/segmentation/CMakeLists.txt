# Sources of core/segmentation are added here with target_sources(uscal_core PRIVATE ...).
