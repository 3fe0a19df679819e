# flypath's logic lives in two shared libraries; each folder is one stage of
# the data flow and adds its own sources to one of them:
#   core/      errors and diagnostics
#   rotation/  quaternions, Euler conventions, SQUAD and other orientation tracks
#   path/      path files (YAML), validation, sampling into per-frame poses
#   pov/       POV-Ray scene emission
#   blender/   Blender's frame, running it, its render driver, reading its cameras
#   export/    camera files for other tools: Blender's camera script, .chan, glTF
#   render/    frame ranges, manifest, child processes, the parallel runner
#   image/     OpenImageIO: sequences, contact sheets, GIF/MP4, comparison, plots
#   report/    motion metrics and reports
#   commands/  one file per subcommand that needs no images, called by the CLI
#   image_commands/  the subcommands that read and write images (assemble,
#              compare), their report pages, the image module's entry point
#   image_module/    the image module's table and its loader, in core
#
# Each folder is in one library. flypath_images: image/, report/ and
# image_commands/, the only code linked with OpenImageIO; flypath_core: every
# other folder. The executable links flypath_core alone and loads
# flypath_images with dlopen when it first needs an image, because loading
# OpenImageIO's ~260 libraries costs ~0.35 s (image_module/image_module.h).
add_library(flypath_core SHARED)
add_library(flypath::core ALIAS flypath_core)
target_include_directories(flypath_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(flypath_core PUBLIC cxx_std_17)
target_link_libraries(flypath_core
    PUBLIC glm::glm yaml-cpp Threads::Threads ${CMAKE_DL_LIBS}
    PRIVATE PNG::PNG flypath_warnings nlohmann_json::nlohmann_json)

# flypath_core (and the executable, below) must compile without OpenImageIO
# (CONTRIBUTING.md, "Layout"). OpenImageIO's include folder is /usr/include on
# Debian, which core needs for everything else, so core's sources instead see,
# first on their include path, a copy of OpenImageIO's header tree in which
# every header is an #error: any include of one, however indirect, fails the
# build and names the header. (tests/layers.cmake checks that the trap works.)
get_target_property(_oiio_dirs OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
list(REMOVE_DUPLICATES _oiio_dirs)
set(FLYPATH_NO_OIIO_DIR ${PROJECT_BINARY_DIR}/no-openimageio)
set(_poisoned 0)
foreach(_dir IN LISTS _oiio_dirs)
    file(GLOB_RECURSE _headers RELATIVE ${_dir} ${_dir}/OpenImageIO/*)
    foreach(_header IN LISTS _headers)
        file(CONFIGURE OUTPUT ${FLYPATH_NO_OIIO_DIR}/${_header} CONTENT
             "#error \"code outside flypath_images includes <${_header}>: OpenImageIO belongs to flypath_images only (CONTRIBUTING.md, Layout)\"\n")
        math(EXPR _poisoned "${_poisoned} + 1")
    endforeach()
endforeach()
if(_poisoned EQUAL 0)
    message(FATAL_ERROR "found no OpenImageIO headers under ${_oiio_dirs} to keep out of flypath_core")
endif()
target_include_directories(flypath_core BEFORE PRIVATE ${FLYPATH_NO_OIIO_DIR})

add_library(flypath_images SHARED)
add_library(flypath::images ALIAS flypath_images)
target_link_libraries(flypath_images
    PUBLIC flypath_core OpenImageIO::OpenImageIO
    PRIVATE flypath_warnings nlohmann_json::nlohmann_json)

# Calls inside each library bind to its own definitions, so the compiler
# inlines them as it would in a static library; no flypath symbol is meant to
# be interposed.
target_compile_options(flypath_core PRIVATE -fno-semantic-interposition)
target_compile_options(flypath_images PRIVATE -fno-semantic-interposition)

# flypath_embed_files(LIBRARY NAME HEADER NAMESPACE FUNCTION FILE [FUNCTION FILE ...]):
# the files (relative to the calling folder) compiled into LIBRARY as
# `std::string_view FUNCTION()`, declared in HEADER (src/embed_files.cmake). Text that
# flypath writes for another language (the report page, Python for Blender, sh) is
# kept as files of that language, so that each is checked as what it is
# (tests/scripts.cmake), and embedded, so that an installed flypath needs no data folder.
function(flypath_embed_files library name header namespace)
    set(_output ${CMAKE_CURRENT_BINARY_DIR}/${name}.cpp)
    set(_files "")
    set(_depends "")
    set(_args ${ARGN})
    while(_args)
        list(POP_FRONT _args _function _file)
        set(_path ${CMAKE_CURRENT_SOURCE_DIR}/${_file})
        if(_files)
            string(APPEND _files "|")
        endif()
        string(APPEND _files "${_function}=${_path}")
        list(APPEND _depends ${_path})
    endwhile()
    add_custom_command(
        OUTPUT ${_output}
        COMMAND ${CMAKE_COMMAND} -DOUTPUT=${_output} -DHEADER=${header} -DNAMESPACE=${namespace}
                "-DFILES=${_files}" -P ${PROJECT_SOURCE_DIR}/src/embed_files.cmake
        DEPENDS ${_depends} ${PROJECT_SOURCE_DIR}/src/embed_files.cmake
        COMMENT "Embedding ${name} (${_depends})"
        VERBATIM)
    # The rule lives in the calling folder and the library in src/: a custom target
    # there runs it before the library compiles the file.
    add_custom_target(flypath_${name} DEPENDS ${_output})
    add_dependencies(${library} flypath_${name})
    target_sources(${library} PRIVATE ${_output})
endfunction()

foreach(stage core rotation path pov blender export render image report commands image_commands
              image_module)
    add_subdirectory(${stage})
endforeach()

# The executable only parses arguments (cli/) and calls the libraries.
add_executable(flypath)
add_subdirectory(cli)
target_link_libraries(flypath PRIVATE flypath::core CLI11::CLI11 flypath_warnings)
# The executable, like flypath_core, never sees OpenImageIO's headers.
target_include_directories(flypath BEFORE PRIVATE ${FLYPATH_NO_OIIO_DIR})
# flypath dlopens libflypath_images.so at run time, so building flypath alone
# (`cmake --build --preset release`) must build the image module too.
add_dependencies(flypath flypath_images)

# Installed: bin/flypath finds its libraries in lib/flypath/ through an
# $ORIGIN-relative RUNPATH (and libflypath_images.so finds libflypath_core.so
# next to itself), so the installed tree can move.
set_target_properties(flypath PROPERTIES INSTALL_RPATH "$ORIGIN/${FLYPATH_BIN_TO_PRIVATE_LIBDIR}")
set_target_properties(flypath_core flypath_images PROPERTIES INSTALL_RPATH "$ORIGIN")
install(TARGETS flypath RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS flypath_core flypath_images LIBRARY DESTINATION ${FLYPATH_PRIVATE_LIBDIR})
