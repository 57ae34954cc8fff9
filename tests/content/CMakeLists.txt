# Content tests: the bundled room's committed files are there and agree with their scene files
# (content_tests, label `content`), and the generator (POV-Ray) still runs at a tiny size and
# its sun mask still matches the analytic one (content_generator_tiny).

add_executable(content_tests test_brick_room.cpp)
target_link_libraries(content_tests PRIVATE pl_test_paths tomlplusplus::tomlplusplus OpenImageIO::OpenImageIO
  glm::glm GTest::gtest_main pl_warnings)
gtest_discover_tests(content_tests PROPERTIES LABELS content DISCOVERY_TIMEOUT 60)

# Always added: without povray (scripts/setup.sh installs it) it fails with that message, it
# is not quietly left out.
add_test(NAME content_generator_tiny
  COMMAND sh ${CMAKE_SOURCE_DIR}/scripts/make_brick_room.sh --tiny --out ${CMAKE_CURRENT_BINARY_DIR}/brick_room_tiny)
set_tests_properties(content_generator_tiny PROPERTIES LABELS content TIMEOUT 60)
