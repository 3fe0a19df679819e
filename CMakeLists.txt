cmake_minimum_required(VERSION 3.25)
project(flypath VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "YAML camera keyframes to POV-Ray flythroughs, with SQUAD orientation interpolation")

option(FLYPATH_WERROR "Treat compiler warnings as errors" OFF)
option(FLYPATH_BUILD_TESTS "Build the Catch2 test suite" ON)
option(FLYPATH_BUILD_BENCHMARKS "Build the Google Benchmark programs when Google Benchmark is installed" ON)
option(FLYPATH_BUILD_FUZZERS "Build the libFuzzer targets (clang; the `fuzz` preset, fuzz/README.md)" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# flypath's two shared libraries are private to it: installed in
# lib/flypath/, not in lib/ where other programs would find unversioned .so
# files. The build tree has the installed tree's layout (bin/ and
# lib/flypath/), because flypath finds libflypath_images.so by a path
# relative to itself (src/image_module/image_module.h).
include(GNUInstallDirs)
set(FLYPATH_PRIVATE_LIBDIR ${CMAKE_INSTALL_LIBDIR}/flypath)
file(RELATIVE_PATH FLYPATH_BIN_TO_PRIVATE_LIBDIR
     ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR}/flypath)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_BINDIR})
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${FLYPATH_PRIVATE_LIBDIR})
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(glm CONFIG REQUIRED)
find_package(yaml-cpp CONFIG REQUIRED)
# JSON that flypath reads and writes (manifest.json): Debian nlohmann-json3-dev.
find_package(nlohmann_json 3 CONFIG REQUIRED)
find_package(OpenImageIO CONFIG REQUIRED)
# libpng: the render runner checks frames without OpenImageIO (render/png_check.h).
find_package(PNG REQUIRED)
# Debian's OpenImageIO 2.4 config lists /usr/include/opencv4 as an include
# directory although flypath needs no OpenCV headers; CMake refuses imported
# targets with missing include paths, so drop the ones that do not exist.
foreach(_property INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
    get_target_property(_dirs OpenImageIO::OpenImageIO ${_property})
    if(_dirs)
        set(_existing "")
        foreach(_dir IN LISTS _dirs)
            if(EXISTS "${_dir}")
                list(APPEND _existing "${_dir}")
            endif()
        endforeach()
        set_target_properties(OpenImageIO::OpenImageIO PROPERTIES ${_property} "${_existing}")
    endif()
endforeach()
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)
find_package(Threads REQUIRED)

# Warnings live on an INTERFACE target that every flypath target links PRIVATE,
# so they never leak to consumers.
add_library(flypath_warnings INTERFACE)
target_compile_options(flypath_warnings INTERFACE
    -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
    $<$<BOOL:${FLYPATH_WERROR}>:-Werror>)

add_subdirectory(src)

if(FLYPATH_BUILD_TESTS)
    enable_testing()
    find_package(Catch2 REQUIRED)
    add_subdirectory(tests)
endif()

# The fuzz targets, and (with tests) their replay over the kept inputs.
add_subdirectory(fuzz)

# Optional, so that a plain `cmake -S . -B build` works without it;
# scripts/setup.sh installs it (libbenchmark-dev).
if(FLYPATH_BUILD_BENCHMARKS)
    find_package(benchmark CONFIG QUIET)
    if(benchmark_FOUND)
        add_subdirectory(bench)
    else()
        message(STATUS "Google Benchmark not found (apt-get install libbenchmark-dev): "
                       "benchmarks are not built")
    endif()
endif()
