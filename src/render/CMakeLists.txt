target_sources(flypath_core PRIVATE png_check.cpp subframe_average.cpp frame_spec.cpp output_folder.cpp content_hash.cpp manifest.cpp manifest_entries.cpp manifest_journal.cpp povray/povray.cpp povray/povray_library.cpp povray/povray_jobs.cpp interrupt_signals.cpp progress.cpp output_layout.cpp frame_jobs.cpp closed_file_watch.cpp povray/povray_backend.cpp povray/povray_clearance.cpp blender/blender_clearance.cpp povray/povray_motion_blur.cpp blender/blender_backend.cpp chunk_size.cpp failure_policy.cpp render_runner.cpp runner_plan.cpp runner_launch.cpp runner_outcomes.cpp runner_subframes.cpp runner_stopping.cpp runner_loop.cpp renderer.cpp mode_renderer.cpp)
target_sources(flypath_core PRIVATE farm_settings.cpp render_scripts.cpp frame_verifier.cpp)
# emit's render.sh and farm slurm's submit.sh and resubmit.sh: their fixed text
# (render_scripts.h).
flypath_embed_files(flypath_core render_scripts_text render/render_scripts.h flypath
    povrayRenderShTemplate scripts/povray_render.sh
    blenderRenderShTemplate scripts/blender_render.sh
    farmSubmitShTemplate scripts/farm_submit.sh
    farmResubmitShTemplate scripts/farm_resubmit.sh)
