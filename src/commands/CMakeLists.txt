target_sources(flypath_core PRIVATE sample_command.cpp check_command.cpp render_command.cpp emit_command.cpp)
