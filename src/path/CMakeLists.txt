target_sources(flypath_core PRIVATE
    camera_path.cpp
    path_file.cpp
    path_fields.cpp
    path_keys.cpp
    orientation_forms.cpp
    path_closed.cpp
    path_checks.cpp
    position_curve.cpp
    arc_length.cpp
    path_report.cpp
    pose_match.cpp
    sampling.cpp
    scene_name.cpp
    suggest.cpp
    yaml_documents.cpp
    yaml_reader.cpp
    yaml_tree.cpp)
