target_sources(flypath_core PRIVATE
    error.cpp check.cpp messages.cpp atomic_file.cpp exit_status.cpp child_process.cpp input_file.cpp
    interrupt_cleanup.cpp scratch_folder.cpp number_format.cpp
    usable_cpus.cpp huge_page_heap.cpp disk_space.cpp json_text.cpp parallel_tasks.cpp quoting.cpp directory_names.cpp
    file_stamp.cpp)

# core/version.h, from project()'s VERSION.
configure_file(version.h.in ${PROJECT_BINARY_DIR}/generated/core/version.h @ONLY)
target_include_directories(flypath_core
    PUBLIC $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>)
