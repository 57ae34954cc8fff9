# tests/hwsim: the hardware-simulation lane (docs/hwsim.md). The driver programs run inside a
# QEMU guest booted by scripts/hwsim/run-guest.sh (image from scripts/hwsim/setup.sh) and turn a
# gpio-sim encoder or a uhid knob while the app (or a stand-in reader) watches; each test is one
# guest boot. Label `hwsim`; RUN_SERIAL because edge timing suffers when the 2 cores are shared.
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

if(TARGET pl_input)
  # The app's own backends (libgpiod, hidapi) against the guest's kernel, without the run loop.
  add_executable(hwsim_input_events hwsim_input_events.cpp)
  target_compile_features(hwsim_input_events PRIVATE cxx_std_20)
  target_link_libraries(hwsim_input_events PRIVATE pl_input pl_warnings)
endif()

# A 256-pixel-wide copy of the bundled room's panorama: the light map is as wide as the
# panorama, and at 4096 pixels llvmpipe under TCG needs over a second a frame, long enough for
# libgpiod v1's 16-event kernel queue to overflow while the loop is busy.
set(hwsim_pano ${CMAKE_CURRENT_BINARY_DIR}/hwsim_room_cyl_256.png)
set(hwsim_pano_src ${CMAKE_SOURCE_DIR}/content/brick_room/room_cyl.jpg)
find_program(HWSIM_OIIOTOOL oiiotool)
if(EXISTS ${hwsim_pano_src} AND HWSIM_OIIOTOOL)
  add_custom_command(OUTPUT ${hwsim_pano}
    COMMAND ${HWSIM_OIIOTOOL} ${hwsim_pano_src} --resize 256x0 -o ${hwsim_pano}
    DEPENDS ${hwsim_pano_src}
    COMMENT "hwsim: small panorama for the guest's player")
  add_custom_target(hwsim_data ALL DEPENDS ${hwsim_pano})
endif()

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
if(TARGET hwsim_input_events)
  list(APPEND hwsim_env HWSIM_INPUT_EVENTS=$<TARGET_FILE:hwsim_input_events>)
endif()
if(TARGET panolight)
  list(APPEND hwsim_env PANOLIGHT_BIN=$<TARGET_FILE:panolight>)
endif()

# hwsim_add_test(NAME SCRIPT): one guest boot running tests/hwsim/SCRIPT; its trace files and the
# guest console stay in the build tree under hwsim-work/NAME.
function(hwsim_add_test name script)
  set(work ${CMAKE_CURRENT_BINARY_DIR}/hwsim-work/${name})
  add_test(NAME hwsim.${name}
           COMMAND ${hwsim_run_guest} --timeout 420 --work ${work}
                   ${CMAKE_CURRENT_SOURCE_DIR}/${script})
  set_tests_properties(hwsim.${name} PROPERTIES LABELS hwsim RUN_SERIAL TRUE TIMEOUT 450
                       ENVIRONMENT "${hwsim_env}")
endfunction()

# Stand-ins: the kernel paths themselves, read with libgpiod's gpiomon and with hidapi.
hwsim_add_test(gpio_edges gpio_edges.sh)
if(HIDAPI_FOUND)
  hwsim_add_test(hid_hotplug hid_hotplug.sh)
endif()

# The app's input backends (pl_input) against the kernel.
if(TARGET hwsim_input_events)
  if(GPIOD_FOUND)
    hwsim_add_test(input_gpio input_gpio.sh)
  endif()
  if(HIDAPI_FOUND)
    hwsim_add_test(input_hid input_hid.sh)
  endif()
  if(GPIOD_FOUND)
    # Bouncing clicks, with edges lost in gpio-sim: one press and one release each (the backend
    # reads the SW line when the debounce window ends).
    hwsim_add_test(button_bounce button_bounce.sh)
  endif()
endif()

# The app: `panolight run` against the simulated encoder and knob.
if(TARGET panolight AND EXISTS ${CMAKE_SOURCE_DIR}/firmware_app/app/cmd_run.cpp)
  hwsim_add_test(run_gpio run_gpio.sh)
  hwsim_add_test(run_hid run_hid.sh)
endif()
