# Sources of this stage. `assemble` and `compare` read and write images, so
# they live in flypath_images; the CLI reaches them through image_module.h.
target_sources(flypath_core PRIVATE
    sample_command.cpp check_command.cpp render_command.cpp emit_command.cpp compare_render.cpp)
target_sources(flypath_images PRIVATE assemble_command.cpp compare_command.cpp)
