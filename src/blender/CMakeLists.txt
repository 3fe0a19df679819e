# Blender: its frame (camera_frames), finding and running it (blender_tool), the render
# driver that `flypath render` and emit's render.sh run in it, and `flypath import`'s
# reader of a .blend's camera, `check --clearance`'s probe script: a stage beside pov/. The Python it runs is in scripts/.
target_sources(flypath_core PRIVATE
    camera_frames.cpp blender_tool.cpp blender_scene.cpp render_driver.cpp camera_import.cpp
    imported_path.cpp clearance_probe.cpp)
flypath_embed_files(flypath_core blender_scripts blender/blender_scripts.h flypath::blender
    flypathCameraPython scripts/flypath_camera.py
    renderDriverPython scripts/render_driver.py
    readCameraPython scripts/read_camera.py
    clearanceProbePython scripts/clearance_probe.py)
