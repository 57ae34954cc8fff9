# Geometry tests: projection, scene loader, beams and oracle against the POV-Ray truth masks,
# the paper and quads methods, the rasterizer; and the bench_geometry benchmark.
# Debian's OpenImageIO config names /usr/include/opencv4 even without libopencv-dev installed;
# drop include folders that do not exist so the test target configures.
get_target_property(_oiio_inc OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
if(_oiio_inc)
  set(_oiio_inc_ok "")
  foreach(_d ${_oiio_inc})
    if(EXISTS "${_d}" OR _d MATCHES "^\\$<")
      list(APPEND _oiio_inc_ok "${_d}")
    endif()
  endforeach()
  set_target_properties(OpenImageIO::OpenImageIO PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_oiio_inc_ok}")
endif()

add_library(pl_geometry_testutil STATIC truth.cpp)
target_compile_definitions(pl_geometry_testutil PUBLIC PANOLIGHT_TRUTH_DIR="${PANOLIGHT_TRUTH_DIR}")
target_link_libraries(pl_geometry_testutil PUBLIC pl_geometry PRIVATE OpenImageIO::OpenImageIO pl_warnings)

file(GLOB GEOMETRY_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(geometry_tests ${GEOMETRY_TEST_SOURCES})
target_link_libraries(geometry_tests PRIVATE pl_geometry pl_geometry_testutil GTest::gtest_main pl_warnings)
gtest_discover_tests(geometry_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# Benchmark: microseconds per recompute (not a test; one quick smoke run is labelled bench-quick).
if(TARGET benchmark::benchmark)
  add_executable(bench_geometry bench_geometry.cpp)
  target_link_libraries(bench_geometry PRIVATE pl_geometry benchmark::benchmark pl_warnings)
  add_test(NAME bench_geometry_smoke
           COMMAND bench_geometry --benchmark_min_time=0.01 --benchmark_filter=quads_4windows$)
  set_tests_properties(bench_geometry_smoke PROPERTIES LABELS bench-quick)
endif()
