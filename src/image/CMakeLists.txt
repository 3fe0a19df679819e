# Sources of this stage: the OpenImageIO code (flypath_images only; the rest
# of flypath reaches it through image_module/image_module.h).
target_sources(flypath_images PRIVATE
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
