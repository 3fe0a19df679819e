# The subcommands that read and write images, `assemble` and `compare`, their
# report pages, and the entry point that hands them (and the frame check) to
# the rest of flypath (flypath_images; the rest reaches them through
# image_module/image_module.h).
target_sources(flypath_images PRIVATE
    assemble_command.cpp compare_command.cpp report_pages.cpp image_module_entry.cpp)
