# tests/cli: the command line as a user types it (check_cli.py): -v / -q / --help before or after
# the command, unknown commands, every pair of contradicting options, and the logged view clamp.
# The flags and view_clamp sections draw (headless GL, label gl); the others exit before a
# display opens (label unit).
set(cli_check /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_cli.py $<TARGET_FILE:panolight>)
add_test(NAME cli.unknown_command COMMAND ${cli_check} ${CMAKE_CURRENT_BINARY_DIR}/unknown unknown)
add_test(NAME cli.contradictions COMMAND ${cli_check} ${CMAKE_CURRENT_BINARY_DIR}/contradictions contradictions)
set_tests_properties(cli.unknown_command cli.contradictions PROPERTIES LABELS unit TIMEOUT 600)
add_test(NAME cli.flags_anywhere COMMAND ${cli_check} ${CMAKE_CURRENT_BINARY_DIR}/flags flags)
add_test(NAME cli.render_views COMMAND ${cli_check} ${CMAKE_CURRENT_BINARY_DIR}/views views)
set_tests_properties(cli.flags_anywhere cli.render_views PROPERTIES LABELS gl TIMEOUT 300)
# compare_png comes from tests/display (added after this folder; the generator expression is
# resolved once every folder is read).
add_test(NAME cli.view_clamp_logged
         COMMAND ${cli_check} ${CMAKE_CURRENT_BINARY_DIR}/view_clamp view_clamp $<TARGET_FILE:compare_png>)
set_tests_properties(cli.view_clamp_logged PROPERTIES LABELS gl TIMEOUT 300)
