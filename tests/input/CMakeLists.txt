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
target_link_libraries(test_input PRIVATE pl_test_paths pl_input pl_display pl_warnings GTest::gtest_main)
gtest_discover_tests(test_input TEST_PREFIX "input." PROPERTIES LABELS unit)

if(PANOLIGHT_BENCH)
  add_executable(bench_input bench_input.cpp)
  target_link_libraries(bench_input PRIVATE pl_input pl_warnings benchmark::benchmark)
  add_test(NAME bench_input_quick COMMAND bench_input --benchmark_min_time=0.01)
  set_tests_properties(bench_input_quick PROPERTIES LABELS bench-quick)
endif()

# `run --input SPEC` with a bad item: exit 1 and exactly one error line, naming the item (the spec
# string is read through the key tables of input/backend_keys.h, as the config's [input.*] are).
add_test(NAME input_spec.bad_item_cli
         COMMAND sh -c "out=$(\"$0\" run --display headless --size 32x24 --frames 1 --input \"$1\" 2>&1); rc=$?; echo \"$out\"; test $rc -eq 1 && test \"$(echo \"$out\" | grep -c 'error:')\" -eq 1 && echo \"$out\" | grep -qxF \"$2\""
                 $<TARGET_FILE:panolight> "gpio:chip=c,a=1,b=2,bias=strong"
                 "panolight: error: input: gpio spec: key 'bias': 'strong' must be pull-up, pull-down, disable or as-is")
set_tests_properties(input_spec.bad_item_cli PROPERTIES LABELS unit)
