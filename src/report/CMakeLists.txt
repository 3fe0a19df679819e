# Sources of this stage (all draw or read images: flypath_images).
target_sources(flypath_images PRIVATE motion_report.cpp motion_plots.cpp path_motion.cpp path_map.cpp
                                      clearance_plot.cpp report_page.cpp)

# The report page's HTML, script and style, embedded into the library
# (report_page.h): flypath writes them next to every report, from the build
# tree or installed.
flypath_embed_files(flypath_images report_page_assets report/report_page.h flypath
    reportPageHtml page/index.html reportPageScript page/report.js reportPageStyle page/report.css)
