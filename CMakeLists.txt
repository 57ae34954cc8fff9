# panolight: embedded kiosk panorama player with a moving sun patch.
# Top-level build: finds Debian-packaged dependencies and adds each area's folder.
cmake_minimum_required(VERSION 3.25)
project(panolight VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

# Warnings are errors in the developers' presets and in CI (CMakePresets.json), not in a user's or
# a packager's plain `cmake -B build`: a newer compiler's new warning must not break their build.
option(PANOLIGHT_WERROR "Treat compiler warnings as errors" OFF)
option(PANOLIGHT_SANITIZE "Build with ASan and UBSan" OFF)
option(PANOLIGHT_TSAN "Build with ThreadSanitizer (the tsan preset)" OFF)
option(PANOLIGHT_FUZZ "Build libFuzzer targets (clang only)" OFF)
option(PANOLIGHT_TESTS "Build the tests" ON)
option(PANOLIGHT_BENCH "Build the Google Benchmark suites" ON)

# A compiler cache, where Debian's ccache is installed: CI and developers rebuild the same
# sources in several presets and clones. Paths are made relative to the source tree so that a
# fresh clone in another folder hits the cache too (CCACHE_BASEDIR, no cwd in the hash).
find_program(PANOLIGHT_CCACHE ccache)
if(PANOLIGHT_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_C_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${CMAKE_SOURCE_DIR}
      CCACHE_NOHASHDIR=1 ${PANOLIGHT_CCACHE})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_C_COMPILER_LAUNCHER})
endif()

# Warnings for our own targets only (never for system headers).
add_library(pl_warnings INTERFACE)
target_compile_options(pl_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion $<$<BOOL:${PANOLIGHT_WERROR}>:-Werror>)
# GCC 12 at -O2/-O3 reports a false -Wrestrict inside libstdc++'s inlined
# operator+(const char*, std::string&&) (GCC bug 105651, fixed in GCC 13): any "lit" + str may
# trip it, so it is switched off for that compiler alone rather than worked around call by call.
target_compile_options(pl_warnings INTERFACE
  $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-restrict>)
if(PANOLIGHT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
  # GCC 12 with ASan at -O1 reports a false -Wmaybe-uninitialized inside libstdc++'s std::regex
  # (its std::function states, tests/content/test_brick_room.cpp): the instrumentation hides the
  # initialisation from the flow analysis, as GCC's manual warns for the sanitizers. The default
  # (Release) build keeps the warning, so only this build drops it.
  target_compile_options(pl_warnings INTERFACE $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
endif()
if(PANOLIGHT_TSAN)
  if(PANOLIGHT_SANITIZE)
    message(FATAL_ERROR "PANOLIGHT_TSAN and PANOLIGHT_SANITIZE cannot be combined")
  endif()
  # panolight starts no threads of its own, but OpenImageIO, OpenEXR and llvmpipe do, and call
  # back into our code or hand us their buffers: TSan checks that nothing we touch is shared.
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

find_package(PkgConfig REQUIRED)
find_package(glm REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 CONFIG QUIET)
if(NOT CLI11_FOUND)
  find_path(CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)
  add_library(CLI11::CLI11 INTERFACE IMPORTED)
  target_include_directories(CLI11::CLI11 INTERFACE ${CLI11_INCLUDE_DIR})
endif()
find_package(OpenImageIO CONFIG REQUIRED) # only the plugin panolight-oiio and some tests link it
find_package(PNG REQUIRED)  # PNG and JPEG are decoded directly (firmware_app/render/image_*.cpp)
find_package(JPEG REQUIRED)
# Debian's OpenImageIO config names /usr/include/opencv4 among its include folders although
# libopenimageio-dev does not need OpenCV; CMake rejects a missing include folder. Drop it.
get_target_property(pl_oiio_dirs OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
set(pl_oiio_existing)
foreach(d IN LISTS pl_oiio_dirs)
  if(EXISTS "${d}" OR d MATCHES "^\\$<")
    list(APPEND pl_oiio_existing "${d}")
  endif()
endforeach()
set_target_properties(OpenImageIO::OpenImageIO PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${pl_oiio_existing}")
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(GLESV2 REQUIRED IMPORTED_TARGET glesv2)

# Optional backends: each one is left out with a message when its library is missing.
pkg_check_modules(GBM IMPORTED_TARGET gbm)
pkg_check_modules(DRM IMPORTED_TARGET libdrm)
pkg_check_modules(X11 IMPORTED_TARGET x11)
pkg_check_modules(GPIOD IMPORTED_TARGET libgpiod)
pkg_check_modules(HIDAPI IMPORTED_TARGET hidapi-hidraw)
pkg_check_modules(EVDEV IMPORTED_TARGET libevdev)
pkg_check_modules(UDEV IMPORTED_TARGET libudev)
pkg_check_modules(SYSTEMD IMPORTED_TARGET libsystemd)
foreach(dep GBM DRM X11 GPIOD HIDAPI EVDEV UDEV SYSTEMD)
  if(${dep}_FOUND)
    message(STATUS "panolight: ${dep} ${${dep}_VERSION} found, backend enabled")
  else()
    message(STATUS "panolight: ${dep} not found, its backend is left out")
  endif()
endforeach()
set(PANOLIGHT_HAVE_KMS OFF)
if(GBM_FOUND AND DRM_FOUND)
  set(PANOLIGHT_HAVE_KMS ON)
endif()

# Each library has its own include root, <folder>/include/<name>/ ("geometry/beam.h" is
# firmware_app/geometry/include/geometry/beam.h), given only to what links it: an include of a
# layer a target does not depend on fails to compile.

set(PANOLIGHT_SHADER_DIR ${CMAKE_SOURCE_DIR}/shaders)
set(PANOLIGHT_CONTENT_DIR ${CMAKE_SOURCE_DIR}/content)

if(PANOLIGHT_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(PANOLIGHT_BENCH)
  find_package(benchmark REQUIRED)
endif()

# Libraries, in data-flow order. Each folder owns its CMakeLists.txt.
foreach(dir base firmware_app/scene firmware_app/geometry firmware_app/control platform/input platform/kms
            platform/display firmware_app/render firmware_app/config firmware_app/app firmware_app platform/deploy)
  add_subdirectory(${dir})
endforeach()
if(PANOLIGHT_TESTS)
  add_subdirectory(tests)
endif()
