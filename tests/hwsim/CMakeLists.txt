# tests/hwsim: the hardware-simulation lane (docs/hwsim.md). The driver programs run inside a
# QEMU guest booted by scripts/hwsim/run-guest.sh (image from scripts/hwsim/setup.sh) and turn a
# gpio-sim encoder or a uhid knob while the app (or a stand-in reader) watches; each test is one
# guest boot. Label `hwsim`. The tests with edge or reconnect timing hold a RESOURCE_LOCK: the
# GPIO ones (edges, bounce, the v1 queue; v1 and v2) hwsim_timing_gpio, the HID ones (reopen and
# disconnect within 1 s) hwsim_timing_hid: one of each kind at a time. It was RUN_SERIAL, which
# kept the second core idle for 419 s of the lane, then one lock for all ten (a 390 s chain at
# load 6-9, longer than the rest of the lane). With ctest -j2 there are two guests at most: a
# GPIO guest beside an HID guest shares the cores as it would beside a kms, evdev or layout
# guest. Should they turn flaky under load, one lock again (or RUN_SERIAL TRUE in
# hwsim_add_test) brings the old behaviour back.
add_executable(hwsim_gpio_driver hwsim_gpio_driver.cpp)
target_compile_features(hwsim_gpio_driver PRIVATE cxx_std_20)
target_link_libraries(hwsim_gpio_driver PRIVATE pl_warnings)
if(GPIOD_FOUND AND GPIOD_VERSION VERSION_LESS 2)
  # --gpiod (loopback wiring on a real board) drives libgpiod v1 output lines.
  target_compile_definitions(hwsim_gpio_driver PRIVATE HWSIM_HAVE_GPIOD_V1)
  target_link_libraries(hwsim_gpio_driver PRIVATE PkgConfig::GPIOD)
endif()

add_executable(hwsim_uhid_knob hwsim_uhid_knob.cpp)
target_compile_features(hwsim_uhid_knob PRIVATE cxx_std_20)
target_link_libraries(hwsim_uhid_knob PRIVATE pl_warnings)

if(HIDAPI_FOUND)
  add_executable(hwsim_hid_probe hwsim_hid_probe.cpp)
  target_compile_features(hwsim_hid_probe PRIVATE cxx_std_20)
  target_link_libraries(hwsim_hid_probe PRIVATE pl_warnings PkgConfig::HIDAPI)
endif()

if(DRM_FOUND)
  # The KMS tests' view of the device: CRTC framebuffer and mode (the console's), connectors.
  add_executable(hwsim_kms_probe hwsim_kms_probe.cpp)
  target_compile_features(hwsim_kms_probe PRIVATE cxx_std_20)
  target_link_libraries(hwsim_kms_probe PRIVATE pl_warnings PkgConfig::DRM)
endif()
# Host side: a QMP screendump against the headless render of the same frame.
add_executable(hwsim_compare_screen hwsim_compare_screen.cpp)
target_compile_features(hwsim_compare_screen PRIVATE cxx_std_20)
target_link_libraries(hwsim_compare_screen PRIVATE pl_render pl_warnings)

# The app's own backends (libgpiod, hidapi) against the guest's kernel, without the run loop.
add_executable(hwsim_input_events hwsim_input_events.cpp)
target_compile_features(hwsim_input_events PRIVATE cxx_std_20)
target_link_libraries(hwsim_input_events PRIVATE pl_input pl_warnings)

# A 256-pixel-wide copy of the bundled room's panorama: the light map is as wide as the
# panorama, and at 4096 pixels llvmpipe under TCG needs over a second a frame, long enough for
# libgpiod v1's 16-event kernel queue to overflow while the loop is busy.
set(hwsim_pano ${CMAKE_CURRENT_BINARY_DIR}/hwsim_room_cyl_256.png)
set(hwsim_pano_src ${CMAKE_SOURCE_DIR}/content/brick_room/room_cyl.jpg)
find_program(HWSIM_OIIOTOOL oiiotool REQUIRED) # openimageio-tools (scripts/setup.sh)
add_custom_command(OUTPUT ${hwsim_pano}
  COMMAND ${HWSIM_OIIOTOOL} ${hwsim_pano_src} --resize 256x0 -o ${hwsim_pano}
  DEPENDS ${hwsim_pano_src}
  COMMENT "hwsim: small panorama for the guest's player")
add_custom_target(hwsim_data ALL DEPENDS ${hwsim_pano})

set(hwsim_run_guest ${CMAKE_SOURCE_DIR}/scripts/hwsim/run-guest.sh)
set(hwsim_env
  HWSIM_GPIO_DRIVER=$<TARGET_FILE:hwsim_gpio_driver>
  HWSIM_UHID_KNOB=$<TARGET_FILE:hwsim_uhid_knob>
  HWSIM_LIB=${CMAKE_SOURCE_DIR}/scripts/hwsim/guest-lib.sh
  HWSIM_CHECK_TRACE=${CMAKE_SOURCE_DIR}/scripts/hwsim/check_trace.py
  HWSIM_SCENE=${CMAKE_SOURCE_DIR}/content/brick_room/scene.toml
  HWSIM_SCENE_IMAGE=${hwsim_pano})
if(HIDAPI_FOUND)
  list(APPEND hwsim_env HWSIM_HID_PROBE=$<TARGET_FILE:hwsim_hid_probe>)
endif()
list(APPEND hwsim_env HWSIM_INPUT_EVENTS=$<TARGET_FILE:hwsim_input_events>)
list(APPEND hwsim_env PANOLIGHT_BIN=$<TARGET_FILE:panolight>)
if(DRM_FOUND)
  list(APPEND hwsim_env HWSIM_KMS_PROBE=$<TARGET_FILE:hwsim_kms_probe>)
endif()
list(APPEND hwsim_env HWSIM_COMPARE_SCREEN=$<TARGET_FILE:hwsim_compare_screen>)

# hwsim_add_test(NAME SCRIPT gpio|hid): one guest boot running tests/hwsim/SCRIPT, holding
# hwsim_timing_gpio or hwsim_timing_hid; its trace files and the
# guest console stay in the build tree under hwsim-work/NAME.
function(hwsim_add_test name script kind)
  set(work ${CMAKE_CURRENT_BINARY_DIR}/hwsim-work/${name})
  add_test(NAME hwsim.${name}
           COMMAND ${hwsim_run_guest} --timeout 420 --work ${work} --share ${CMAKE_BINARY_DIR}
                   ${CMAKE_CURRENT_SOURCE_DIR}/${script})
  set_tests_properties(hwsim.${name} PROPERTIES LABELS hwsim RESOURCE_LOCK hwsim_timing_${kind} TIMEOUT 450
                       ENVIRONMENT "${hwsim_env}")
  hwsim_chain(${kind} hwsim.${name})
endfunction()

# hwsim_chain(gpio|hid TEST): each lock's tests run one after the other anyway; the GPIO ones are
# the lane's critical chain (seven, 200-285 s). ctest -j2 starts the deepest dependencies first, so
# the boots' fixtures went first and the chain after them (COST alone does not change that, tried).
# Each test of a lock now DEPENDS on the one before (an order only: a failed test does not stop
# the next), so the chain's head starts at once and the chain runs beside the boots. Within a
# depth ctest starts the higher COST first (a COST set here wins over the measured times): COST
# 1000 puts a chain test ahead of the fixtures at its depth, and hwsim.out_of_tree (below) DEPENDS
# on each chain's last test, so that none sits at depth 0 behind the fixtures at depth 1 (seen:
# v2.run_gpio started last, 44 s with one core idle; then the three HID tests, 63 s).
set_property(GLOBAL PROPERTY hwsim_chain_last_gpio "")
set_property(GLOBAL PROPERTY hwsim_chain_last_hid "")
function(hwsim_chain kind test)
  get_property(last GLOBAL PROPERTY hwsim_chain_last_${kind})
  if(last)
    set_property(TEST ${test} APPEND PROPERTY DEPENDS ${last})
  endif()
  set_tests_properties(${test} PROPERTIES COST 1000)
  set_property(GLOBAL PROPERTY hwsim_chain_last_${kind} ${test})
endfunction()

# Stand-ins: the kernel paths themselves, read with libgpiod's gpiomon and with hidapi.
hwsim_add_test(gpio_edges gpio_edges.sh gpio)
if(HIDAPI_FOUND)
  hwsim_add_test(hid_hotplug hid_hotplug.sh hid)
endif()

# The app's input backends (pl_input) against the kernel.
if(GPIOD_FOUND)
  hwsim_add_test(input_gpio input_gpio.sh gpio)
endif()
if(HIDAPI_FOUND)
  hwsim_add_test(input_hid input_hid.sh hid)
endif()
if(GPIOD_FOUND)
  # Bouncing clicks, with edges lost in gpio-sim: one press and one release each (the backend
  # reads the SW line when the debounce window ends).
  hwsim_add_test(button_bounce button_bounce.sh gpio)
endif()

# The app: `panolight run` against the simulated encoder and knob.
hwsim_add_test(run_gpio run_gpio.sh gpio)
hwsim_add_test(run_hid run_hid.sh hid)

# libgpiod v2 for real: a second build of panolight against libgpiod 2.x built from Debian 13's
# own source package (scripts/hwsim/setup-gpiod2.sh; Debian 12 has only 1.6), and the GPIO tests
# again with its binaries in the guest (they find libgpiod.so.3 through their RUNPATH).
# The target hwsim_gpiod2 (in ALL, after this build's panolight and hwsim_input_events, so that
# the shared ccache holds all but the objects that see gpiod.h) configures and builds it: a build
# step, not a test (it was the fixture hwsim.v2.build: up to 197 s of the timed lane after a
# change to many files). hwsim.v2.binaries, the tests' fixture, only checks it is there and up to
# date. The tests reuse this build's drivers, which do not link libgpiod. Set
# PANOLIGHT_HWSIM_GPIOD2_PREFIX to setup-gpiod2.sh --print-prefix.
set(PANOLIGHT_HWSIM_GPIOD2_PREFIX "" CACHE PATH
    "libgpiod 2.x prefix (scripts/hwsim/setup-gpiod2.sh --print-prefix): adds the hwsim.v2.* tests")
if(PANOLIGHT_HWSIM_GPIOD2_PREFIX AND GPIOD_FOUND AND GPIOD_VERSION VERSION_LESS 2 AND
   TARGET hwsim_input_events)
  # Beside this build, at the same depth below the source tree: ccache (CCACHE_BASEDIR) then sees
  # the same relative paths and compiler lines, and only what includes gpiod.h is compiled again.
  set(v2_build ${CMAKE_BINARY_DIR}-gpiod2)
  set(v2_args ${PANOLIGHT_HWSIM_GPIOD2_PREFIX} ${CMAKE_SOURCE_DIR} ${v2_build} ${CMAKE_BUILD_TYPE}
      ${CMAKE_CXX_COMPILER})
  add_custom_target(hwsim_gpiod2 ALL
    COMMAND ${CMAKE_SOURCE_DIR}/scripts/hwsim/build-gpiod2.sh ${v2_args}
    COMMENT "hwsim: panolight and hwsim_input_events against libgpiod 2 in ${v2_build}" USES_TERMINAL)
  add_dependencies(hwsim_gpiod2 panolight hwsim_input_events)
  add_test(NAME hwsim.v2.binaries COMMAND ${CMAKE_SOURCE_DIR}/scripts/hwsim/build-gpiod2.sh --check ${v2_args})
  set_tests_properties(hwsim.v2.binaries PROPERTIES LABELS hwsim TIMEOUT 60 FIXTURES_SETUP hwsim_gpiod2)
  # The same layout as this build: the v2 binaries live at the same relative paths.
  file(RELATIVE_PATH v2_events_rel ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/hwsim_input_events)
  set(v2_env ${hwsim_env})
  list(FILTER v2_env EXCLUDE REGEX "^(HWSIM_INPUT_EVENTS|PANOLIGHT_BIN)=")
  list(APPEND v2_env HWSIM_INPUT_EVENTS=${v2_build}/${v2_events_rel} HWSIM_GPIOD_API=2)
  get_target_property(v2_pano_dir panolight BINARY_DIR)
  file(RELATIVE_PATH v2_pano_rel ${CMAKE_BINARY_DIR} ${v2_pano_dir}/panolight)
  list(APPEND v2_env PANOLIGHT_BIN=${v2_build}/${v2_pano_rel})
  function(hwsim_add_v2_test name script)
    set(work ${CMAKE_CURRENT_BINARY_DIR}/hwsim-work/v2.${name})
    add_test(NAME hwsim.v2.${name}
             COMMAND ${hwsim_run_guest} --timeout 420 --work ${work} --share ${CMAKE_BINARY_DIR}
                     ${CMAKE_CURRENT_SOURCE_DIR}/${script})
    # The v1 twins' timing lock (hwsim_add_test), no longer RUN_SERIAL. A lock of their own let the
    # lane finish in 334 s, but hwsim.button_bounce then failed once in its stall phase (3 presses
    # for 2 clicks) with v2.button_bounce beside it (docs/hwsim.md): taken back, cause not proven.
    set_tests_properties(hwsim.v2.${name} PROPERTIES LABELS hwsim RESOURCE_LOCK hwsim_timing_gpio TIMEOUT 450
                         FIXTURES_REQUIRED hwsim_gpiod2 ENVIRONMENT "${v2_env}")
    hwsim_chain(gpio hwsim.v2.${name})
  endfunction()
  hwsim_add_v2_test(input_gpio input_gpio.sh)
  hwsim_add_v2_test(button_bounce button_bounce.sh)
  hwsim_add_v2_test(run_gpio run_gpio.sh)
endif()

# Shared boots: one guest boot runs several scenarios one after the other (a player start under
# TCG costs 7-19 s, a boot 5-11 s more), checked on the host afterwards (scenarios_host.sh): the
# boot is a CTest fixture (hwsim.<BOOT>.run, scenarios_host.sh --record) and each scenario its own
# test reading its verdict (scenario_result.sh), so one scenario's failure fails its test only.
# hwsim_add_boot(BOOT "TEST=SCENARIO;..." COMMAND... [ENV VAR=VALUE...]): COMMAND gets the
# scenarios as its last argument joined by commas, where it holds @SCENARIOS@.
function(hwsim_add_boot boot tests)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "" "COMMAND;ENV")
  set(work ${CMAKE_CURRENT_BINARY_DIR}/hwsim-work/${boot})
  set(scenarios "")
  foreach(pair IN LISTS tests)
    string(REPLACE "=" ";" pair "${pair}")
    list(GET pair 1 scenario)
    list(APPEND scenarios ${scenario})
  endforeach()
  string(REPLACE ";" "," scenarios "${scenarios}")
  list(TRANSFORM arg_COMMAND REPLACE "@SCENARIOS@" "${scenarios}")
  list(TRANSFORM arg_COMMAND REPLACE "@WORK@" "${work}")
  add_test(NAME hwsim.${boot}.run COMMAND ${arg_COMMAND})
  set_tests_properties(hwsim.${boot}.run PROPERTIES LABELS hwsim TIMEOUT 450 FIXTURES_SETUP hwsim_${boot}
                       ENVIRONMENT "${hwsim_env};HWSIM_RUN_GUEST_ARGS=--share ${CMAKE_BINARY_DIR};${arg_ENV}")
  foreach(pair IN LISTS tests)
    string(REPLACE "=" ";" pair "${pair}")
    list(GET pair 0 name)
    list(GET pair 1 scenario)
    add_test(NAME hwsim.${name} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scenario_result.sh ${work} ${scenario})
    set_tests_properties(hwsim.${name} PROPERTIES LABELS hwsim TIMEOUT 30 FIXTURES_REQUIRED hwsim_${boot})
  endforeach()
endfunction()

# The display: `panolight run --display kms` on the kernel's bochs and virtio-gpu DRM drivers
# (kms_host.sh boots the guest with the device and a QMP socket; tests/hwsim/kms.sh runs in it).
# One full player start a boot, so that a boot stays near 30 s. Not in a timing lock: no
# edge timing here, two boots may share the two cores.
if(DRM_FOUND AND PANOLIGHT_HAVE_KMS)
  # hwsim_add_kms_boot(BOOT DRIVER SIZE[,OPTS] "TEST=SCENARIO;..." ENV...)
  function(hwsim_add_kms_boot boot driver size tests)
    hwsim_add_boot(kms_${boot} "${tests}"
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/kms_host.sh --record @WORK@ ${driver} ${size} @SCENARIOS@
      ENV ${ARGN})
  endfunction()
  # bochs: xmax/ymax bound the EDID's modes (up to 1920x1080 for the hd scenario); vgamem=32M:
  # the default 16 MB cannot hold the two 1920x1080 buffers a page flip needs (docs/hwsim.md).
  set(bochs_hd 320x240,xmax=1920,ymax=1080,vgamem=32M)
  # One full player start a boot (badmode's two refusals are short): two made the boots 36-48 s on
  # a quiet host (a start is 6-13 s of guest time, the boot and the modules 6-9 s); one is 20-28 s.
  hwsim_add_kms_boot(bochs bochs ${bochs_hd} "kms_bochs_atomic=screen;kms_badmode=badmode")
  hwsim_add_kms_boot(master bochs ${bochs_hd} "kms_master=master")
  hwsim_add_kms_boot(legacy bochs ${bochs_hd} "kms_bochs_legacy=screen-legacy")
  hwsim_add_kms_boot(hd bochs ${bochs_hd} "kms_bochs_1080p=hd")
  hwsim_add_kms_boot(virtio virtio-gpu 320x240 "kms_virtio_atomic=fail")
  # virtio-gpu as card0 and a second device, bochs with its default 16 MB of vgamem (loaded only
  # by the enomem scenario, as card1): 1920x1080's first page flip gets ENOMEM.
  hwsim_add_kms_boot(enomem virtio-gpu 320x240 "kms_bochs_enomem=enomem"
                     HWSIM_KMS_EXTRA_DEVICE=bochs-display,xres=320,yres=240,xmax=1920,ymax=1080)
  # A 0.5 Hz mode: under TCG a 320x240 frame takes 0.1-2.6 s on the loaded machine, and QEMU's
  # EDID offers nothing smaller (xres=160 or 64 are refused), so the render is faster than the
  # refresh only this way. 7 frames: 5 intervals for check_trace.py's 4 (12 cost 11 s more).
  # kms_unpaced: the same with --clock unpaced: frames at the render's pace (bochs flips at once).
  hwsim_add_kms_boot(pacing bochs 320x240,xmax=640,ymax=480,refresh_rate=500
                     "kms_pacing=pacing;kms_unpaced=unpaced"
                     HWSIM_KMS_MODE=320x240 HWSIM_KMS_FRAMES=7)
endif()

# An out-of-source build folder under /tmp (issue: it used to fail every test with exit 127).
if(DRM_FOUND)
  add_test(NAME hwsim.out_of_tree COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/out_of_tree.sh)
  set_tests_properties(hwsim.out_of_tree PROPERTIES LABELS hwsim TIMEOUT 180 ENVIRONMENT "${hwsim_env}")
  foreach(kind gpio hid) # after both chains, so that their last tests are not at depth 0 (hwsim_chain)
    get_property(last GLOBAL PROPERTY hwsim_chain_last_${kind})
    if(last)
      set_property(TEST hwsim.out_of_tree APPEND PROPERTY DEPENDS ${last})
    endif()
  endforeach()
endif()

# evdev knobs through the real kernel: uinput devices playing the rotary-encoder driver and a
# PowerMate, read by `panolight run --input evdev:name=...`.
if(EVDEV_FOUND)
  add_executable(hwsim_uinput_knob hwsim_uinput_knob.cpp)
  target_compile_features(hwsim_uinput_knob PRIVATE cxx_std_20)
  target_link_libraries(hwsim_uinput_knob PRIVATE pl_warnings)
  # One boot a type: both in one boot took 50-80 s (two player starts).
  foreach(type rotary powermate)
    hwsim_add_boot(evdev_${type} "evdev_${type}=${type}"
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scenarios_host.sh --record @WORK@ @SCENARIOS@
              -- ${CMAKE_CURRENT_SOURCE_DIR}/evdev_run.sh @SCENARIOS@
      ENV HWSIM_UINPUT_KNOB=$<TARGET_FILE:hwsim_uinput_knob>)
  endforeach()
endif()
