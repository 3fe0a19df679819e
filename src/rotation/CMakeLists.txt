target_sources(flypath_core PRIVATE quaternion.cpp euler.cpp orientation_track.cpp)
