# platform/deploy: how the kiosk is installed. Install rules for the data, the systemd unit, the
# udev rules and the sysusers.d user, and CPack's .deb. The panolight binary's own rule is in
# firmware_app/, the default config's in firmware_app/control/. See docs/kiosk.md.
#
# For a package, configure with -DCMAKE_INSTALL_PREFIX=/usr: the unit then runs /usr/bin/panolight
# with /etc/panolight/panolight.toml, and the system files go where Debian keeps them.
include(GNUInstallDirs)

if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(pl_unit_default /lib/systemd/system)
  set(pl_udev_default /lib/udev/rules.d)
  set(pl_sysusers_default /usr/lib/sysusers.d)
else()
  set(pl_unit_default ${CMAKE_INSTALL_PREFIX}/lib/systemd/system)
  set(pl_udev_default ${CMAKE_INSTALL_PREFIX}/lib/udev/rules.d)
  set(pl_sysusers_default ${CMAKE_INSTALL_PREFIX}/lib/sysusers.d)
endif()
# Empty cache values follow the prefix (a cached default would stick after a prefix change).
set(PANOLIGHT_SYSTEMD_UNIT_DIR "" CACHE PATH "where panolight.service is installed (empty: from the prefix)")
set(PANOLIGHT_UDEV_RULES_DIR "" CACHE PATH "where 60-panolight.rules is installed (empty: from the prefix)")
set(PANOLIGHT_SYSUSERS_DIR "" CACHE PATH "where the sysusers.d file is installed (empty: from the prefix)")
set(pl_unit_dir ${PANOLIGHT_SYSTEMD_UNIT_DIR})
set(pl_udev_dir ${PANOLIGHT_UDEV_RULES_DIR})
set(pl_sysusers_dir ${PANOLIGHT_SYSUSERS_DIR})
if(NOT pl_unit_dir)
  set(pl_unit_dir ${pl_unit_default})
endif()
if(NOT pl_udev_dir)
  set(pl_udev_dir ${pl_udev_default})
endif()
if(NOT pl_sysusers_dir)
  set(pl_sysusers_dir ${pl_sysusers_default})
endif()

set(PANOLIGHT_BIN_DIR ${CMAKE_INSTALL_FULL_BINDIR})
set(PANOLIGHT_CONFIG_DIR ${CMAKE_INSTALL_FULL_SYSCONFDIR}/panolight)
set(PANOLIGHT_DATA_DIR ${CMAKE_INSTALL_FULL_DATADIR}/panolight)
set(PANOLIGHT_DOC_DIR ${CMAKE_INSTALL_FULL_DOCDIR})
configure_file(panolight.service.in ${CMAKE_CURRENT_BINARY_DIR}/panolight.service @ONLY)

install(FILES ${CMAKE_CURRENT_BINARY_DIR}/panolight.service DESTINATION ${pl_unit_dir})
install(FILES 60-panolight.rules DESTINATION ${pl_udev_dir})
install(FILES panolight.sysusers DESTINATION ${pl_sysusers_dir} RENAME panolight.conf)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/shaders/ DESTINATION ${PANOLIGHT_DATA_DIR}/shaders
        FILES_MATCHING PATTERN "*.glsl")
# Each bundled room as /usr/share/panolight/<room>/ (the run loop's default scene is
# .../brick_room/scene.toml), without its generator sources (POV-Ray scene, tool) or the
# reference renders the tests compare against: the player needs the panoramas and scene files.
install(DIRECTORY ${CMAKE_SOURCE_DIR}/content/ DESTINATION ${PANOLIGHT_DATA_DIR}
        PATTERN "src" EXCLUDE PATTERN "reference_*" EXCLUDE PATTERN "panolight.toml" EXCLUDE)
if(EXISTS ${CMAKE_SOURCE_DIR}/docs/kiosk.md)
  install(FILES ${CMAKE_SOURCE_DIR}/docs/kiosk.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
endif()

# What tests/deploy checks after `cmake --install` into a DESTDIR (relative to it).
set(PANOLIGHT_INSTALLED_FILES
  ${PANOLIGHT_BIN_DIR}/panolight
  ${PANOLIGHT_CONFIG_DIR}/panolight.toml
  ${pl_unit_dir}/panolight.service
  ${pl_udev_dir}/60-panolight.rules
  ${pl_sysusers_dir}/panolight.conf
  ${PANOLIGHT_DATA_DIR}/shaders/view.frag.glsl
  ${PANOLIGHT_DATA_DIR}/brick_room/scene.toml
  ${PANOLIGHT_DATA_DIR}/brick_room/room_cyl.jpg
  ${PANOLIGHT_DATA_DIR}/brick_room/room_equirect.jpg
  CACHE INTERNAL "")
set(PANOLIGHT_INSTALLED_UNIT_DIR ${pl_unit_dir} CACHE INTERNAL "")
set(PANOLIGHT_UNIT_FILE ${CMAKE_CURRENT_BINARY_DIR}/panolight.service CACHE INTERNAL "")

# --- the .deb ---------------------------------------------------------------------------------
set(pl_debian ${CMAKE_CURRENT_BINARY_DIR}/debian)
file(MAKE_DIRECTORY ${pl_debian})
foreach(script postinst prerm postrm)
  file(COPY ${CMAKE_CURRENT_SOURCE_DIR}/debian/${script} DESTINATION ${pl_debian}
       FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
endforeach()
# dpkg keeps the booth's edits to the config across upgrades only for files listed here.
file(WRITE ${pl_debian}/conffiles "${PANOLIGHT_CONFIG_DIR}/panolight.toml\n")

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
# Absolute destinations (/etc, /lib/systemd, /lib/udev) go into the package tree, not the host.
set(CPACK_SET_DESTDIR ON)
set(CPACK_PACKAGING_INSTALL_PREFIX ${CMAKE_INSTALL_PREFIX})
# Library dependencies from the binary itself (dpkg-shlibdeps: libegl1, libgbm1, libdrm2,
# libopenimageio2.4, libgpiod2, libhidapi-hidraw0, libevdev2, libudev1, libsystemd0, ...), plus
# what is loaded at run time and so invisible to it: Mesa's EGL and DRI drivers (vc4/v3d), and
# systemd for sysusers and the unit.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libegl-mesa0, libgl1-mesa-dri, systemd, udev")
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA "${pl_debian}/postinst;${pl_debian}/prerm;${pl_debian}/postrm;${pl_debian}/conffiles")
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
include(CPack)
