# Blender's and glTF/Nuke's frames (camera_frames), and the files flypath hands
# to Blender and other tools: a stage beside pov/.
target_sources(flypath_core PRIVATE camera_frames.cpp camera_export.cpp camera_import.cpp blender_tool.cpp)
