# Sources of this stage. `assemble` and `compare` read and write images, so
# they live in flypath_images, with the entry point that hands them (and the
# frame check) to the rest of flypath; flypath_core holds the loader that the
# CLI and `render` reach them through (image_module.h).
target_sources(flypath_core PRIVATE
    sample_command.cpp export_command.cpp import_command.cpp check_command.cpp render_command.cpp
    emit_command.cpp compare_render.cpp image_module_loader.cpp shell_words.cpp farm_settings.cpp
    status_command.cpp farm_command.cpp)
target_sources(flypath_images PRIVATE
    assemble_command.cpp compare_command.cpp report_pages.cpp image_module_entry.cpp)
# Where the loader looks for libflypath_images.so, relative to the executable's
# folder: the same in the build tree and the installed tree (top CMakeLists.txt).
set_source_files_properties(image_module_loader.cpp TARGET_DIRECTORY flypath_core PROPERTIES
    COMPILE_DEFINITIONS FLYPATH_IMAGE_MODULE_DIR="${FLYPATH_BIN_TO_PRIVATE_LIBDIR}")
