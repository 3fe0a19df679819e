target_sources(flypath_core PRIVATE quaternion.cpp euler.cpp orientation_mode.cpp orientation_track.cpp
    segment_tracks.cpp rotation_spline.cpp squad_control_points.cpp)
