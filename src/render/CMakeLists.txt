target_sources(flypath_core PRIVATE frame_spec.cpp content_hash.cpp manifest.cpp povray.cpp child_process.cpp interrupt_signals.cpp progress.cpp render_runner.cpp)
