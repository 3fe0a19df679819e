# Sources of this stage: target_sources(flypath_core PRIVATE ...)
target_sources(flypath_core PRIVATE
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
    comparison_sequence.cpp)
