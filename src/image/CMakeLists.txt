# Sources of this stage: the OpenImageIO code (flypath_images), and the
# loader that the rest of flypath reaches it through (flypath_core).
target_sources(flypath_images PRIVATE
    frame_sequence.cpp
    text.cpp
    contact_sheet.cpp
    gif_writer.cpp
    video_writer.cpp
    sequence_assembler.cpp
    image_compare.cpp
    heatmap.cpp
    side_by_side.cpp
    plot.cpp
    comparison_sequence.cpp
    image_module_entry.cpp)
target_sources(flypath_core PRIVATE image_module_loader.cpp)
# Where the loader looks for libflypath_images.so, relative to the executable's
# folder: the same in the build tree and the installed tree (top CMakeLists.txt).
set_source_files_properties(image_module_loader.cpp TARGET_DIRECTORY flypath_core PROPERTIES
    COMPILE_DEFINITIONS FLYPATH_IMAGE_MODULE_DIR="${FLYPATH_BIN_TO_PRIVATE_LIBDIR}")
