# Sources of this stage (all draw or read images: flypath_images).
target_sources(flypath_images PRIVATE motion_report.cpp motion_plots.cpp path_motion.cpp
                                      report_page.cpp path_map.cpp)

# The report page's HTML, script and style, embedded into the library
# (report_page.h): flypath writes them next to every report, from the build
# tree or installed.
set(_page ${CMAKE_CURRENT_SOURCE_DIR}/page)
set(_embedded ${CMAKE_CURRENT_BINARY_DIR}/report_page_assets.cpp)
add_custom_command(
    OUTPUT ${_embedded}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${_embedded} -DHTML=${_page}/index.html
            -DSCRIPT=${_page}/report.js -DSTYLE=${_page}/report.css
            -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_page.cmake
    DEPENDS ${_page}/index.html ${_page}/report.js ${_page}/report.css
            ${CMAKE_CURRENT_SOURCE_DIR}/embed_page.cmake
    COMMENT "Embedding the report page (src/report/page)"
    VERBATIM)
# The rule lives in this folder and flypath_images in src/: a custom target
# here runs it before the library compiles the file.
add_custom_target(flypath_report_page DEPENDS ${_embedded})
add_dependencies(flypath_images flypath_report_page)
target_sources(flypath_images PRIVATE ${_embedded})
