# tests/control: NOAA solar position against published values; the controller and demo mode on
# a fixed clock.
if(NOT TARGET pl_control)
  return()
endif()
add_executable(test_control test_solar.cpp test_controller.cpp test_demo.cpp)
target_link_libraries(test_control PRIVATE pl_control pl_warnings GTest::gtest_main)
gtest_discover_tests(test_control PROPERTIES LABELS unit)
