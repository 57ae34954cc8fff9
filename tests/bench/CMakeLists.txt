# tests/bench: the benchmark suite. pl_benchsuite measures (CSV); scripts/bench/run_all.sh runs
# it and draws the charts. Not a test of timings: bench_quick (label bench-quick) runs the
# --quick mode and checks only that each CSV is produced and well formed.
add_executable(pl_benchsuite benchsuite.cpp bench_common.cpp bench_accuracy.cpp bench_sweep.cpp bench_frame.cpp)
target_link_libraries(pl_benchsuite PRIVATE pl_test_paths pl_render pl_display pl_geometry CLI11::CLI11 pl_warnings)

add_test(NAME bench_quick
  COMMAND ${CMAKE_SOURCE_DIR}/scripts/bench/run_all.sh --quick --no-charts
          --bin $<TARGET_FILE:pl_benchsuite> --out ${CMAKE_CURRENT_BINARY_DIR}/bench_quick)
set_tests_properties(bench_quick PROPERTIES LABELS bench-quick TIMEOUT 180)
