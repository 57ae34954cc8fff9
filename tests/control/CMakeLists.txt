# tests/control: NOAA solar position against published values; the controller and demo mode on
# a fixed clock.
add_executable(test_control test_solar.cpp test_controller.cpp test_demo.cpp test_showcase.cpp)
target_link_libraries(test_control PRIVATE pl_test_paths pl_control pl_warnings GTest::gtest_main)
gtest_discover_tests(test_control PROPERTIES LABELS unit)

# Benchmark: per-frame controller cost (not a test; one quick smoke run is labelled bench-quick).
if(PANOLIGHT_BENCH)
  add_executable(bench_control bench_control.cpp)
  target_link_libraries(bench_control PRIVATE pl_control benchmark::benchmark pl_warnings)
  add_test(NAME bench_control_smoke COMMAND bench_control --benchmark_min_time=0.01)
  set_tests_properties(bench_control_smoke PROPERTIES LABELS bench-quick)
endif()
