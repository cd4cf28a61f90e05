# Sources of core/simulation are added here with target_sources(uscal_core PRIVATE ...).
