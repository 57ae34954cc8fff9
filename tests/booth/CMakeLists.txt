# tests/booth: setting up a booth through the command line (issue 15): `panolight fit` on the
# worked example's marks and on broken copies of them, `overlay` and `render --overlay`,
# `devices` on this machine and on a fake sysfs tree, `run --input auto`.
add_test(NAME booth_cli
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/booth_cli.sh $<TARGET_FILE:panolight> ${CMAKE_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/booth_cli)
set_tests_properties(booth_cli PROPERTIES LABELS gl TIMEOUT 300)
