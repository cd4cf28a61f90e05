# Sources of core/io are added here with target_sources(uscal_core PRIVATE ...).
