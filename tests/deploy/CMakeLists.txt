# tests/deploy: the systemd unit passes `systemd-analyze verify` (and a hardening threshold);
# `cmake --install` into a temporary DESTDIR puts every file where the unit and docs say; the
# .deb installs under /usr, with exactly the files of an install with the prefix /usr, and its
# binary runs from a throwaway root (check_deb.sh).
add_test(NAME deploy.unit_verify
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/verify_unit.sh ${PANOLIGHT_UNIT_FILE}
          ${PANOLIGHT_INSTALLED_BIN} ${CMAKE_CURRENT_BINARY_DIR}/unit_verify)
set_tests_properties(deploy.unit_verify PROPERTIES LABELS deploy SKIP_RETURN_CODE 77)

add_test(NAME deploy.install
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DDESTDIR=${CMAKE_CURRENT_BINARY_DIR}/install_root
          "-DEXPECTED=${PANOLIGHT_INSTALLED_FILES}" -DUNIT_DIR=${PANOLIGHT_INSTALLED_UNIT_DIR}
          -DBIN=${PANOLIGHT_INSTALLED_BIN} -DCONFIG=${PANOLIGHT_INSTALLED_CONFIG}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_install.cmake)
# Both write BUILD_DIR/install_manifest.txt.
set_tests_properties(deploy.install PROPERTIES LABELS deploy RESOURCE_LOCK pl_install_manifest)

add_test(NAME deploy.deb
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_deb.sh ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/deb
          ${PANOLIGHT_DEB_FILES})
set_tests_properties(deploy.deb PROPERTIES LABELS deploy RESOURCE_LOCK pl_install_manifest TIMEOUT 300)

add_test(NAME deploy.sysusers
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_sysusers.sh ${CMAKE_SOURCE_DIR}/platform/deploy/panolight.sysusers
          ${CMAKE_CURRENT_BINARY_DIR}/sysusers_root)
set_tests_properties(deploy.sysusers PROPERTIES LABELS deploy SKIP_RETURN_CODE 77)
