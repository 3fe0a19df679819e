# Sources of this stage (all draw or read images: flypath_images).
target_sources(flypath_images PRIVATE motion_report.cpp motion_plots.cpp path_motion.cpp path_map.cpp)
