# Sources of core/evaluation are added here with target_sources(uscal_core PRIVATE ...).
