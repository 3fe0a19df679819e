target_sources(flypath PRIVATE main.cpp options.cpp parse_errors.cpp version.cpp sample_cli.cpp check_cli.cpp render_cli.cpp emit_cli.cpp assemble_cli.cpp compare_cli.cpp)
