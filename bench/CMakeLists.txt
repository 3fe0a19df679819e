# Google Benchmark programs (run by hand or by bench/*.sh; never by ctest).
add_executable(bench_rotation bench_rotation.cpp)
target_link_libraries(bench_rotation PRIVATE flypath::core benchmark::benchmark flypath_warnings)
