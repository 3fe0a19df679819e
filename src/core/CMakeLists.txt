target_sources(flypath_core PRIVATE error.cpp atomic_file.cpp child_process.cpp)
