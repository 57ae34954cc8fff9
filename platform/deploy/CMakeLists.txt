# platform/deploy: how the kiosk is installed. Install rules for the data, the config, the
# systemd unit, the udev rules and the sysusers.d user, and CPack's .deb. The panolight binary's
# own rule is in firmware_app/. See docs/kiosk.md.
#
# Every destination is relative to the prefix, or decided at install time from it
# (install_system.cmake): `cmake --install` puts the files under the build's prefix, and CPack
# always packages under /usr, with the unit, rules and sysusers where Debian puts them
# (/usr/lib/systemd/system, /usr/lib/udev/rules.d, /usr/lib/sysusers.d) and the config in /etc.
include(GNUInstallDirs)
include(system_dirs.cmake)

install(CODE "set(PL_DEPLOY_SOURCE_DIR \"${CMAKE_CURRENT_SOURCE_DIR}\")
set(PL_DEPLOY_BINARY_DIR \"${CMAKE_CURRENT_BINARY_DIR}\")
set(PL_CONFIG_FILE \"${CMAKE_SOURCE_DIR}/content/panolight.toml\")")
install(SCRIPT install_system.cmake)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/shaders/ DESTINATION share/panolight/shaders
        FILES_MATCHING PATTERN "*.glsl")
# Each bundled room as /usr/share/panolight/<room>/ (the run loop's default scene is
# .../brick_room/scene.toml, found beside the executable), without its generator sources
# (POV-Ray scene, tool) or the reference renders the tests compare against.
install(DIRECTORY ${CMAKE_SOURCE_DIR}/content/ DESTINATION share/panolight
        PATTERN "src" EXCLUDE PATTERN "reference_*" EXCLUDE PATTERN "panolight.toml" EXCLUDE)
install(FILES ${CMAKE_SOURCE_DIR}/docs/kiosk.md DESTINATION share/doc/panolight)

# What tests/deploy checks after `cmake --install` (this build's prefix) and in the .deb (/usr).
function(pl_expected_files prefix var)
  panolight_system_dirs("${prefix}")
  set(${var}
    ${pl_bin_dir}/panolight
    ${prefix}/lib/panolight/panolight-oiio.so
    ${pl_config_dir}/panolight.toml
    ${pl_unit_dir}/panolight.service
    ${pl_udev_dir}/60-panolight.rules
    ${pl_sysusers_dir}/panolight.conf
    ${pl_data_dir}/shaders/view.frag.glsl
    ${pl_data_dir}/brick_room/scene.toml
    ${pl_data_dir}/brick_room/room_cyl.jpg
    ${pl_data_dir}/brick_room/room_equirect.jpg
    ${pl_doc_dir}/kiosk.md
    PARENT_SCOPE)
endfunction()
pl_expected_files("${CMAKE_INSTALL_PREFIX}" pl_files)
set(PANOLIGHT_INSTALLED_FILES ${pl_files} CACHE INTERNAL "")
pl_expected_files(/usr pl_files)
set(PANOLIGHT_DEB_FILES ${pl_files} CACHE INTERNAL "")
panolight_system_dirs("${CMAKE_INSTALL_PREFIX}")
set(PANOLIGHT_INSTALLED_UNIT_DIR ${pl_unit_dir} CACHE INTERNAL "")
set(PANOLIGHT_INSTALLED_BIN ${pl_bin_dir}/panolight CACHE INTERNAL "")
set(PANOLIGHT_INSTALLED_CONFIG ${pl_config_dir}/panolight.toml CACHE INTERNAL "")
# The unit as this build's prefix would install it, for `systemd-analyze verify` (tests/deploy).
set(PANOLIGHT_BIN_DIR ${pl_bin_dir})
set(PANOLIGHT_CONFIG_DIR ${pl_config_dir})
set(PANOLIGHT_DOC_DIR ${pl_doc_dir})
configure_file(panolight.service.in ${CMAKE_CURRENT_BINARY_DIR}/panolight.service @ONLY)
set(PANOLIGHT_UNIT_FILE ${CMAKE_CURRENT_BINARY_DIR}/panolight.service CACHE INTERNAL "")

# --- the .deb ---------------------------------------------------------------------------------
set(pl_debian ${CMAKE_CURRENT_BINARY_DIR}/debian)
file(MAKE_DIRECTORY ${pl_debian})
foreach(script postinst prerm postrm)
  file(COPY ${CMAKE_CURRENT_SOURCE_DIR}/debian/${script} DESTINATION ${pl_debian}
       FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
endforeach()
# dpkg keeps the booth's edits to the config across upgrades only for files listed here.
file(WRITE ${pl_debian}/conffiles "/etc/panolight/panolight.toml\n")

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME panolight)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "panolight maintainers <panolight@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "kiosk panorama player with a knob-driven sun patch")
set(CPACK_PACKAGE_DESCRIPTION "Shows a panorama fullscreen on KMS/DRM (Raspberry Pi 4 class hardware) and
draws where sunlight through the room's windows falls, driven by a rotary knob
(GPIO, Surface Dial, ShuttleXpress) or a demo cycle. Runs as a systemd service.")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
# Always /usr, whatever CMAKE_INSTALL_PREFIX the build used: CPack installs into its staging tree
# through DESTDIR with the prefix /usr, so install_system.cmake takes the /usr paths (and /etc).
set(CPACK_SET_DESTDIR ON)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_INSTALL_PREFIX /usr)
# Library dependencies from the binary itself (dpkg-shlibdeps: libegl1, libgbm1, libdrm2,
# libopenimageio2.4, libgpiod2, libhidapi-hidraw0, libevdev2, libudev1, libsystemd0, ...), plus
# what is loaded at run time and so invisible to it: Mesa's EGL and DRI drivers (vc4/v3d), and
# systemd for sysusers and the unit.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libegl-mesa0, libgl1-mesa-dri, systemd, udev")
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA "${pl_debian}/postinst;${pl_debian}/prerm;${pl_debian}/postrm;${pl_debian}/conffiles")
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
include(CPack)
