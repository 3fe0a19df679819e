#Sources of this stage : target_sources(flypath_core PRIVATE...)
target_sources(flypath_core PRIVATE motion_report.cpp motion_plots.cpp path_motion.cpp)
