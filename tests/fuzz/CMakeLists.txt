# tests/fuzz: libFuzzer targets for every parser that reads files or device bytes (issue 8).
# Built only with -DPANOLIGHT_FUZZ=ON and clang (`cmake --preset fuzz`). Each target is also a
# CTest test labelled `fuzz` that runs PANOLIGHT_FUZZ_SECONDS on its seed corpus, plus one that
# replays tests/fuzz/regressions/<target>/ (inputs that once crashed) when that folder has files.
if(NOT PANOLIGHT_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "PANOLIGHT_FUZZ needs clang (libFuzzer): use `cmake --preset fuzz`")
endif()

set(PANOLIGHT_FUZZ_SECONDS 60 CACHE STRING "Seconds each fuzz target runs in its CTest test")
# Where each target keeps the inputs it finds (a folder per target). Empty: the build tree, so a
# fresh build starts again from the committed seeds. CI points it at a folder that outlives the
# clone (.ci/run), so that each run's fuzzing goes on from where the last one stopped.
set(PANOLIGHT_FUZZ_CORPUS "" CACHE PATH "Folder that keeps the fuzz corpora between builds")
set(PL_FUZZ_SANITIZE address,undefined)
set(PL_FUZZ_COMPILE_FLAGS -fsanitize=fuzzer-no-link,${PL_FUZZ_SANITIZE} -fno-sanitize-recover=all
    -fno-omit-frame-pointer -g)

# Coverage and sanitizers must reach the parsers themselves, not just the fuzz entry points.
# The pl_* libraries are built without them (flags are per target here), so each fuzz target
# links an instrumented copy of the libraries it needs: same sources, definitions, includes and
# dependencies, compiled with the fuzz flags. pl_X_fuzz replaces pl_X down the dependency tree.
function(pl_fuzz_instrumented_copy lib)
  if(TARGET ${lib}_fuzz)
    return()
  endif()
  get_target_property(srcs ${lib} SOURCES)
  get_target_property(dir ${lib} SOURCE_DIR)
  set(abs_srcs)
  foreach(s ${srcs})
    if(IS_ABSOLUTE ${s})
      list(APPEND abs_srcs ${s})
    else()
      list(APPEND abs_srcs ${dir}/${s})
    endif()
  endforeach()
  add_library(${lib}_fuzz STATIC EXCLUDE_FROM_ALL ${abs_srcs})
  foreach(prop COMPILE_DEFINITIONS INCLUDE_DIRECTORIES INTERFACE_INCLUDE_DIRECTORIES COMPILE_OPTIONS)
    get_target_property(v ${lib} ${prop})
    if(v)
      set_property(TARGET ${lib}_fuzz PROPERTY ${prop} ${v})
    endif()
  endforeach()
  target_compile_options(${lib}_fuzz PRIVATE ${PL_FUZZ_COMPILE_FLAGS})
  get_target_property(deps ${lib} LINK_LIBRARIES)
  if(deps)
    foreach(d ${deps})
      if(TARGET ${d} AND d MATCHES "^pl_")
        get_target_property(type ${d} TYPE)
        if(type STREQUAL "STATIC_LIBRARY")
          pl_fuzz_instrumented_copy(${d})
          set(d ${d}_fuzz)
        endif()
      endif()
      target_link_libraries(${lib}_fuzz PUBLIC ${d})
    endforeach()
  endif()
endfunction()

# The image wrapper alone (pl_render also holds the GL passes, which the fuzzer does not need).
pl_fuzz_instrumented_copy(pl_base)
# libpng and libjpeg-turbo are linked in; other formats go through the (uninstrumented) OpenImageIO
# plugin of this build, which fuzz_image depends on.
list(TRANSFORM PL_IMAGE_LOAD_SOURCES PREPEND ${CMAKE_SOURCE_DIR}/firmware_app/render/ OUTPUT_VARIABLE pl_image_srcs)
add_library(pl_image_load_fuzz STATIC EXCLUDE_FROM_ALL ${pl_image_srcs})
target_compile_options(pl_image_load_fuzz PRIVATE ${PL_FUZZ_COMPILE_FLAGS})
target_compile_definitions(pl_image_load_fuzz PRIVATE ${PL_OIIO_PLUGIN_DEFS})
target_include_directories(pl_image_load_fuzz PUBLIC ${CMAKE_SOURCE_DIR}/firmware_app/render/include
                           PRIVATE ${CMAKE_SOURCE_DIR}/firmware_app/render)
target_link_libraries(pl_image_load_fuzz PUBLIC pl_base_fuzz PNG::PNG JPEG::JPEG ${CMAKE_DL_LIBS} PRIVATE pl_warnings)

set(PL_FUZZ_TARGETS)
function(pl_add_fuzzer name lib)
  set(env "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1" "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
  add_executable(${name} ${name}.cpp)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,${PL_FUZZ_SANITIZE} -fno-sanitize-recover=all
                         -fno-omit-frame-pointer -g)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,${PL_FUZZ_SANITIZE})
  if(NOT TARGET ${lib}_fuzz)
    pl_fuzz_instrumented_copy(${lib})
  endif()
  target_link_libraries(${name} PRIVATE ${lib}_fuzz pl_warnings)

  set(seeds ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set(work ${CMAKE_CURRENT_BINARY_DIR}/corpus/${name})
  if(PANOLIGHT_FUZZ_CORPUS)
    set(work ${PANOLIGHT_FUZZ_CORPUS}/${name})
  endif()
  set(artifacts ${CMAKE_CURRENT_BINARY_DIR}/artifacts/${name})
  file(MAKE_DIRECTORY ${work} ${artifacts})
  # New inputs go to the build tree's corpus (first folder); the committed seeds stay as they are.
  add_test(NAME ${name}
           COMMAND ${name} -max_total_time=${PANOLIGHT_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048
                   -print_final_stats=1 -artifact_prefix=${artifacts}/ ${work} ${seeds})
  math(EXPR limit "${PANOLIGHT_FUZZ_SECONDS} + 120")
  set_tests_properties(${name} PROPERTIES LABELS fuzz TIMEOUT ${limit} ENVIRONMENT "${env}")
  file(GLOB regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}/*)
  if(regressions)
    add_test(NAME ${name}_regressions COMMAND ${name} -timeout=10 -rss_limit_mb=2048 ${regressions})
    set_tests_properties(${name}_regressions PROPERTIES LABELS fuzz ENVIRONMENT "${env}")
  endif()
  set(PL_FUZZ_TARGETS ${PL_FUZZ_TARGETS} ${name} PARENT_SCOPE)
endfunction()

pl_add_fuzzer(fuzz_scene pl_geometry)
pl_add_fuzzer(fuzz_fit pl_geometry)
pl_add_fuzzer(fuzz_config pl_config)
pl_add_fuzzer(fuzz_mock_script pl_input)
pl_add_fuzzer(fuzz_hid pl_input)
pl_add_fuzzer(fuzz_quadrature pl_input)
pl_add_fuzzer(fuzz_image pl_image_load)
add_dependencies(fuzz_image panolight-oiio)
add_custom_target(fuzzers DEPENDS ${PL_FUZZ_TARGETS})
