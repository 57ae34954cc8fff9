# tests/config: the config loader (every key type, line numbers, ranges) and `panolight check-config`.
add_executable(test_config test_config.cpp test_input_keys.cpp)
target_link_libraries(test_config PRIVATE pl_test_paths pl_config pl_input pl_warnings GTest::gtest_main)
gtest_discover_tests(test_config PROPERTIES LABELS unit)

# The command itself: exit 0 and "FILE: ok" for the default config, exit 1 and FILE:LINE lines
# for a bad one.
add_test(NAME check_config.default_ok
         COMMAND panolight check-config ${CMAKE_SOURCE_DIR}/content/panolight.toml)
set_tests_properties(check_config.default_ok PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "panolight.toml: ok")
add_test(NAME check_config.bad_lists_lines
         COMMAND sh -c "\"$0\" check-config \"$1\"; test $? -eq 1" $<TARGET_FILE:panolight>
                 ${CMAKE_CURRENT_SOURCE_DIR}/bad.toml)
set_tests_properties(check_config.bad_lists_lines PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "bad.toml:5: key 'display.width': must be an integer, not a string.*bad.toml:9: key 'knob.degres_per_detent': unknown key")
add_test(NAME check_config.missing_file
         COMMAND sh -c "\"$0\" check-config /nonexistent/panolight.toml; test $? -eq 1" $<TARGET_FILE:panolight>)
set_tests_properties(check_config.missing_file PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "/nonexistent/panolight.toml: cannot open")
