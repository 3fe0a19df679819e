# Google Benchmark programs (run by hand or by bench/*.sh; never by ctest).
add_executable(bench_rotation bench_rotation.cpp)
target_link_libraries(bench_rotation PRIVATE flypath::core benchmark::benchmark flypath_warnings)

# check's peak angular speed against dense sampling (docs/benchmarks.md, "Path scale").
add_executable(check_peak_accuracy check_peak_accuracy.cpp)
target_link_libraries(check_peak_accuracy PRIVATE flypath::core flypath_warnings)

# yaml-cpp's parser alone over a file: the floor under the path loader's time.
add_executable(yaml_scan_time yaml_scan_time.cpp)
target_link_libraries(yaml_scan_time PRIVATE yaml-cpp flypath_warnings)
