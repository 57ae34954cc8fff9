# install_system.cmake: runs at install time (install(SCRIPT) in CMakeLists.txt), so that the
# paths follow the prefix of this install, not the one the build was configured with:
# `cmake --install build [--prefix P]` uses the build's (or P), CPack always /usr. Installs the
# config, the unit (its ExecStart and config path filled in for this prefix), the udev rules and
# the sysusers.d file. file(INSTALL) honours DESTDIR and lists each file in the install manifest.
# Set by CMakeLists.txt before this runs: PL_DEPLOY_SOURCE_DIR, PL_DEPLOY_BINARY_DIR, PL_CONFIG_FILE.
include(${PL_DEPLOY_SOURCE_DIR}/system_dirs.cmake)
panolight_system_dirs("${CMAKE_INSTALL_PREFIX}")
set(PANOLIGHT_BIN_DIR ${pl_bin_dir})
set(PANOLIGHT_CONFIG_DIR ${pl_config_dir})
set(PANOLIGHT_DOC_DIR ${pl_doc_dir})
set(staged ${PL_DEPLOY_BINARY_DIR}/staged${CMAKE_INSTALL_PREFIX})
configure_file(${PL_DEPLOY_SOURCE_DIR}/panolight.service.in ${staged}/panolight.service @ONLY)

file(INSTALL ${PL_CONFIG_FILE} DESTINATION ${pl_config_dir})
file(INSTALL ${staged}/panolight.service DESTINATION ${pl_unit_dir})
file(INSTALL ${PL_DEPLOY_SOURCE_DIR}/60-panolight.rules DESTINATION ${pl_udev_dir})
file(INSTALL ${PL_DEPLOY_SOURCE_DIR}/panolight.sysusers DESTINATION ${pl_sysusers_dir} RENAME panolight.conf)
