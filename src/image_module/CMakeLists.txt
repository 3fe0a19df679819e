# The image module as flypath_core sees it: the table of libflypath_images.so's
# entry points (image_module.h) and the loader that finds and dlopens it.
target_sources(flypath_core PRIVATE image_module_loader.cpp)
# Where the loader looks for libflypath_images.so, relative to the executable's
# folder: the same in the build tree and the installed tree (top CMakeLists.txt).
set_source_files_properties(image_module_loader.cpp TARGET_DIRECTORY flypath_core PROPERTIES
    COMPILE_DEFINITIONS FLYPATH_IMAGE_MODULE_DIR="${FLYPATH_BIN_TO_PRIVATE_LIBDIR}")
