# Sources of core/robust are added here with target_sources(uscal_core PRIVATE ...).
