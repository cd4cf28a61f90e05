# Sources of core/statemachine are added here with target_sources(uscal_core PRIVATE ...).
