# Tests: one folder per area, each with its own CMakeLists.txt. Everything runs under CTest.
# Labels: unit, gl, x11, gles2, sim (simulated-input runs), hwsim, fuzz, bench-quick.
set(PANOLIGHT_TEST_DATA ${CMAKE_SOURCE_DIR}/tests/data)
# The truth masks live beside the checkout in ../shared/truth (not copied into the project).
get_filename_component(PANOLIGHT_SHARED_DIR ${CMAKE_SOURCE_DIR}/../shared ABSOLUTE)
set(PANOLIGHT_TRUTH_DIR ${PANOLIGHT_SHARED_DIR}/truth)
file(GLOB test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(d ${test_dirs})
  if(IS_DIRECTORY ${d} AND EXISTS ${d}/CMakeLists.txt)
    add_subdirectory(${d})
  endif()
endforeach()
