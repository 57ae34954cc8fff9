# pl_input: the input seam (input.h) and its backends. Pure decoding logic is always built;
# each device backend is built when its library was found (see the top-level CMakeLists).
add_library(pl_input STATIC
  input_spec.cpp
  backend_keys.cpp
  quadrature.cpp
  hid_descriptor.cpp
  evdev_translate.cpp
  mock_script.cpp
  reopener.cpp
  backend_mock.cpp
  backend_keyboard.cpp
  backend_missing.cpp
  device_list.cpp
  device_probe.cpp)
target_include_directories(pl_input PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pl_input PUBLIC pl_base PRIVATE pl_warnings)

set(PL_HAVE_GPIOD 0)
set(PL_GPIOD_V2 0)
if(GPIOD_FOUND)
  set(PL_HAVE_GPIOD 1)
  if(GPIOD_VERSION VERSION_GREATER_EQUAL 2.0)
    set(PL_GPIOD_V2 1)
  endif()
  target_sources(pl_input PRIVATE backend_gpio.cpp)
  target_link_libraries(pl_input PRIVATE PkgConfig::GPIOD)
endif()
set(PL_HAVE_HIDAPI 0)
if(HIDAPI_FOUND)
  set(PL_HAVE_HIDAPI 1)
  target_sources(pl_input PRIVATE backend_hid.cpp)
  target_link_libraries(pl_input PRIVATE PkgConfig::HIDAPI)
endif()
set(PL_HAVE_EVDEV 0)
if(EVDEV_FOUND)
  set(PL_HAVE_EVDEV 1)
  target_sources(pl_input PRIVATE backend_evdev.cpp)
  target_link_libraries(pl_input PRIVATE PkgConfig::EVDEV)
endif()
target_compile_definitions(pl_input PRIVATE PL_HAVE_GPIOD=${PL_HAVE_GPIOD} PL_GPIOD_V2=${PL_GPIOD_V2}
  PL_HAVE_HIDAPI=${PL_HAVE_HIDAPI} PL_HAVE_EVDEV=${PL_HAVE_EVDEV})
