# flypath's logic lives in two shared libraries; each folder is one stage of
# the data flow and adds its own sources to one of them:
#   core/      errors and diagnostics
#   rotation/  quaternions, Euler conventions, SQUAD and other orientation tracks
#   path/      path files (YAML), validation, sampling into per-frame poses
#   pov/       POV-Ray scene emission
#   render/    frame ranges, manifest, child processes, the parallel runner
#   image/     OpenImageIO: sequences, contact sheets, GIF/MP4, comparison, plots
#   report/    motion metrics and reports
#   commands/  one function per subcommand, called by the CLI
#
# flypath_core: everything that does not touch images. flypath_images: image/,
# report/ and the `assemble` and `compare` commands, the only code linked with
# OpenImageIO. The executable links flypath_core alone and loads
# flypath_images with dlopen when it first needs an image, because loading
# OpenImageIO's ~260 libraries costs ~0.35 s (image/image_module.h).
add_library(flypath_core SHARED)
add_library(flypath::core ALIAS flypath_core)
target_include_directories(flypath_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(flypath_core PUBLIC cxx_std_17)
target_link_libraries(flypath_core
    PUBLIC glm::glm yaml-cpp Threads::Threads ${CMAKE_DL_LIBS}
    PRIVATE flypath_warnings)

add_library(flypath_images SHARED)
add_library(flypath::images ALIAS flypath_images)
target_link_libraries(flypath_images
    PUBLIC flypath_core OpenImageIO::OpenImageIO
    PRIVATE flypath_warnings)

# Calls inside each library bind to its own definitions, so the compiler
# inlines them as it would in a static library; no flypath symbol is meant to
# be interposed.
target_compile_options(flypath_core PRIVATE -fno-semantic-interposition)
target_compile_options(flypath_images PRIVATE -fno-semantic-interposition)

foreach(stage core rotation path pov render image report commands)
    add_subdirectory(${stage})
endforeach()

# The executable only parses arguments (cli/) and calls the libraries.
add_executable(flypath)
add_subdirectory(cli)
target_link_libraries(flypath PRIVATE flypath::core CLI11::CLI11 flypath_warnings)

# Installed: bin/flypath finds its libraries in lib/flypath/ through an
# $ORIGIN-relative RUNPATH (and libflypath_images.so finds libflypath_core.so
# next to itself), so the installed tree can move.
set_target_properties(flypath PROPERTIES INSTALL_RPATH "$ORIGIN/${FLYPATH_BIN_TO_PRIVATE_LIBDIR}")
set_target_properties(flypath_core flypath_images PROPERTIES INSTALL_RPATH "$ORIGIN")
install(TARGETS flypath RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS flypath_core flypath_images LIBRARY DESTINATION ${FLYPATH_PRIVATE_LIBDIR})
