target_sources(flypath_core PRIVATE error.cpp atomic_file.cpp input_file.cpp exact_number.cpp)
