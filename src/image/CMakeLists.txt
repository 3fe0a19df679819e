# Sources of this stage: target_sources(flypath_core PRIVATE ...)
