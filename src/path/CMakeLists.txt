target_sources(flypath_core PRIVATE camera_path.cpp path_file.cpp sampling.cpp)
