# tests/deploy: the systemd unit passes `systemd-analyze verify` (and a hardening threshold), and
# `cmake --install` into a temporary DESTDIR puts every file where the unit and docs say.
include(GNUInstallDirs)
if(NOT DEFINED PANOLIGHT_UNIT_FILE)
  return() # platform/deploy not configured
endif()
add_test(NAME deploy.unit_verify
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/verify_unit.sh ${PANOLIGHT_UNIT_FILE}
          ${CMAKE_INSTALL_FULL_BINDIR}/panolight ${CMAKE_CURRENT_BINARY_DIR}/unit_verify)
set_tests_properties(deploy.unit_verify PROPERTIES LABELS deploy SKIP_RETURN_CODE 77)

add_test(NAME deploy.install
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DDESTDIR=${CMAKE_CURRENT_BINARY_DIR}/install_root
          "-DEXPECTED=${PANOLIGHT_INSTALLED_FILES}" -DUNIT_DIR=${PANOLIGHT_INSTALLED_UNIT_DIR}
          -DBIN=${CMAKE_INSTALL_FULL_BINDIR}/panolight -DCONFIG=${CMAKE_INSTALL_FULL_SYSCONFDIR}/panolight/panolight.toml
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_install.cmake)
set_tests_properties(deploy.install PROPERTIES LABELS deploy)

add_test(NAME deploy.sysusers
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_sysusers.sh ${CMAKE_SOURCE_DIR}/platform/deploy/panolight.sysusers
          ${CMAKE_CURRENT_BINARY_DIR}/sysusers_root)
set_tests_properties(deploy.sysusers PROPERTIES LABELS deploy SKIP_RETURN_CODE 77)
