# tests/input: unit tests of pl_input's pure logic and the mock backend (label unit), and the
# bench_input benchmark (decoder throughput, event-to-output latency; quick run: bench-quick).
add_executable(test_input
  test_quadrature.cpp
  test_hid.cpp
  test_evdev.cpp
  test_mock.cpp
  test_spec.cpp
  test_reopener.cpp
  test_devices.cpp
  test_backend_keys.cpp)
target_link_libraries(test_input PRIVATE pl_input pl_display pl_warnings GTest::gtest_main)
target_compile_definitions(test_input PRIVATE PANOLIGHT_DOCS_DIR="${CMAKE_SOURCE_DIR}/docs")
gtest_discover_tests(test_input TEST_PREFIX "input." PROPERTIES LABELS unit)

if(PANOLIGHT_BENCH)
  add_executable(bench_input bench_input.cpp)
  target_link_libraries(bench_input PRIVATE pl_input pl_warnings benchmark::benchmark)
  add_test(NAME bench_input_quick COMMAND bench_input --benchmark_min_time=0.01)
  set_tests_properties(bench_input_quick PROPERTIES LABELS bench-quick)
endif()
