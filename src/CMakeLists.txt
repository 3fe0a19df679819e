# flypath_core holds all logic; each folder is one stage of the data flow and
# adds its own sources:
#   core/      errors and diagnostics
#   rotation/  quaternions, Euler conventions, SQUAD and other orientation tracks
#   path/      path files (YAML), validation, sampling into per-frame poses
#   pov/       POV-Ray scene emission
#   render/    frame ranges, manifest, child processes, the parallel runner
#   image/     OpenImageIO: sequences, contact sheets, GIF/MP4, comparison, plots
#   report/    motion metrics and reports
#   commands/  one function per subcommand, called by the CLI
add_library(flypath_core STATIC)
add_library(flypath::core ALIAS flypath_core)
target_include_directories(flypath_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(flypath_core PUBLIC cxx_std_17)
target_link_libraries(flypath_core
    PUBLIC glm::glm yaml-cpp OpenImageIO::OpenImageIO Threads::Threads
    PRIVATE flypath_warnings)

foreach(stage core rotation path pov render image report commands)
    add_subdirectory(${stage})
endforeach()

# The executable only parses arguments (cli/) and calls the library.
add_executable(flypath)
add_subdirectory(cli)
target_link_libraries(flypath PRIVATE flypath::core CLI11::CLI11 flypath_warnings)
