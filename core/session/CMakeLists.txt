# Sources of core/session are added here with target_sources(uscal_core PRIVATE ...).
