# A sampled path as camera files other tools read (`flypath export`): Blender's camera
# script, Nuke's .chan and glTF 2.0. A stage after blender/, whose frames and camera Python
# it uses. The script's fixed part is scripts/blender_camera.py.
target_sources(flypath_core PRIVATE
    camera_export.cpp blender_camera_script.cpp chan_file.cpp gltf_file.cpp)
flypath_embed_files(flypath_core export_scripts export/blender_camera_script.h flypath
    blenderCameraPythonBody scripts/blender_camera.py)
