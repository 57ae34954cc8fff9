# Geometry tests: projection, scene loader, beams and oracle against the POV-Ray truth masks,
# the paper and quads methods, the rasterizer; and the bench_geometry benchmark.

# Mask comparison and the truth folder's location (no image I/O: the plain unit tests start fast).
add_library(pl_geometry_testutil STATIC truth.cpp)
target_link_libraries(pl_geometry_testutil PUBLIC pl_geometry PRIVATE pl_test_paths pl_warnings)

add_executable(geometry_tests test_projection.cpp test_scene.cpp test_oracle.cpp test_quads_random.cpp
               test_stability.cpp test_fit.cpp test_yaw.cpp test_overlay.cpp)
target_link_libraries(geometry_tests PRIVATE pl_geometry pl_geometry_testutil GTest::gtest_main pl_warnings)
gtest_discover_tests(geometry_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# Against the POV-Ray truth masks (read with OpenImageIO, in this binary only).
add_executable(geometry_truth_tests truth_io.cpp test_oracle_truth.cpp test_quads_truth.cpp)
target_link_libraries(geometry_truth_tests PRIVATE pl_geometry pl_geometry_testutil OpenImageIO::OpenImageIO
                      GTest::gtest_main pl_warnings)
gtest_discover_tests(geometry_truth_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# Benchmark: microseconds per recompute (not a test; one quick smoke run is labelled bench-quick).
if(PANOLIGHT_BENCH)
  add_executable(bench_geometry bench_geometry.cpp)
  target_link_libraries(bench_geometry PRIVATE pl_geometry benchmark::benchmark pl_warnings)
  add_test(NAME bench_geometry_smoke
           COMMAND bench_geometry --benchmark_min_time=0.01 --benchmark_filter=quads_4windows$)
  set_tests_properties(bench_geometry_smoke PROPERTIES LABELS bench-quick)
endif()

# The `panolight quads` command: JSON for a truth case, and usage errors exit 2.
add_test(NAME quads_cli_json
         COMMAND panolight quads --scene ${PANOLIGHT_TRUTH_DIR}/corner/scene.toml --size 1024x256)
set_tests_properties(quads_cli_json PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "\"size\": \\[1024, 256\\].*\"face\": \"x_min\", \"window\": 0.*\"quads\": \\[\\[\\[")
add_test(NAME quads_cli_bad_sun
         COMMAND ${CMAKE_COMMAND} -E env panolight_dummy=1 $<TARGET_FILE:panolight> quads
                 --scene ${PANOLIGHT_TRUTH_DIR}/corner/scene.toml --sun 10)
set_tests_properties(quads_cli_bad_sun PROPERTIES LABELS unit WILL_FAIL TRUE)
add_test(NAME quads_cli_missing_scene COMMAND panolight quads --scene ${CMAKE_CURRENT_BINARY_DIR}/no-such-scene.toml)
set_tests_properties(quads_cli_missing_scene PROPERTIES LABELS unit WILL_FAIL TRUE)

# `panolight fit`'s accuracy against the noise on the marks, as CSV (scripts/fit_accuracy_chart.py
# draws docs/img/fit_accuracy.svg from it). A tool, not a test.
add_executable(fit_accuracy fit_accuracy.cpp)
target_link_libraries(fit_accuracy PRIVATE pl_geometry pl_warnings)
