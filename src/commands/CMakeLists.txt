target_sources(flypath_core PRIVATE render_command.cpp emit_command.cpp)
