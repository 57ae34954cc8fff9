# system_dirs.cmake: where the kiosk's system files go for an install prefix, one rule for the
# install itself (install_system.cmake, run by `cmake --install` and by CPack) and for the
# tests' expectations (CMakeLists.txt). Under /usr they go where Debian puts them; under another
# prefix P (a /usr/local or scratch install) everything stays under P.
#
#   prefix /usr: /etc/panolight, /usr/lib/systemd/system, /usr/lib/udev/rules.d, /usr/lib/sysusers.d
#   prefix P:    P/etc/panolight, P/lib/systemd/system,   P/lib/udev/rules.d,   P/lib/sysusers.d
function(panolight_system_dirs prefix)
  if(prefix STREQUAL "/usr")
    set(etc /etc)
  else()
    set(etc ${prefix}/etc)
  endif()
  set(pl_bin_dir ${prefix}/bin PARENT_SCOPE)
  set(pl_config_dir ${etc}/panolight PARENT_SCOPE)
  set(pl_data_dir ${prefix}/share/panolight PARENT_SCOPE)
  set(pl_doc_dir ${prefix}/share/doc/panolight PARENT_SCOPE)
  set(pl_unit_dir ${prefix}/lib/systemd/system PARENT_SCOPE)
  set(pl_udev_dir ${prefix}/lib/udev/rules.d PARENT_SCOPE)
  set(pl_sysusers_dir ${prefix}/lib/sysusers.d PARENT_SCOPE)
endfunction()
