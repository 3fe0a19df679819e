# Sources of this stage: target_sources(flypath_core PRIVATE ...)
target_sources(flypath_core PRIVATE sample_command.cpp check_command.cpp render_command.cpp emit_command.cpp)
target_sources(flypath_core PRIVATE assemble_command.cpp compare_command.cpp compare_render.cpp)
