# Renderer tests (label gl): view sampling and golden views against a CPU reference, tiles, image
# loading, light-map masks against the geometry's oracle and the POV-Ray truth masks. The same
# GL tests run again under MESA_GLES_VERSION_OVERRIDE=2.0 (label gles2: a GLES 2.0 context, GLSL
# ES 1.00) and with GLES 3, explicit gradients, derivatives and NPOT switched off (label gles2:
# the Raspberry Pi 3 class path: bordered textures, no mipmaps).
add_executable(render_tests gl_fixture.cpp test_view.cpp test_tiles.cpp test_image_load.cpp test_lightmap.cpp
  test_exr_header_check.cpp test_gl_robustness.cpp test_yaw_render.cpp test_lightmap_errors.cpp
  test_view_light.cpp test_image_decoders.cpp test_view_mesh.cpp test_start_up.cpp)
target_link_libraries(render_tests PRIVATE pl_test_paths pl_app pl_render pl_display pl_geometry pl_oiio GTest::gtest_main pl_warnings
  ${CMAKE_DL_LIBS})
gtest_discover_tests(render_tests PROPERTIES LABELS gl DISCOVERY_TIMEOUT 60)
# (gtest_discover_tests passes PROPERTIES through as a flat list: one label and one variable each.)
gtest_discover_tests(render_tests TEST_PREFIX "gles2." PROPERTIES LABELS gles2
  ENVIRONMENT "MESA_GLES_VERSION_OVERRIDE=2.0" DISCOVERY_TIMEOUT 60)
gtest_discover_tests(render_tests TEST_PREFIX "gles2_minimal." PROPERTIES LABELS gles2
  ENVIRONMENT "PANOLIGHT_GL_DISABLE=gles3,grad,npot,derivatives" DISCOVERY_TIMEOUT 60)

# Bad images through the command line: exit 1 and one line naming the file.
add_test(NAME render.bad_images_cli
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_images_cli.sh $<TARGET_FILE:panolight> ${CMAKE_CURRENT_BINARY_DIR}/bad_images)
set_tests_properties(render.bad_images_cli PROPERTIES LABELS gl)

# Start-up (the panorama decoded on a worker beside the EGL start, the CPU mip chain): the first
# frame equals the serial start-up's and a later frame's; bad images and a failing display give
# the serial start-up's one error line (start_up_cli.py).
add_test(NAME render.start_up_cli
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/start_up_cli.py $<TARGET_FILE:panolight> ${CMAKE_CURRENT_BINARY_DIR}/start_up)
set_tests_properties(render.start_up_cli PROPERTIES LABELS gl TIMEOUT 600)

# The shader warm-up (PanoramaRenderer::warm_up): with an empty Mesa shader cache, the frames after
# the warm-up add no file to it, i.e. compile no program and no shader variant (warm_up_cli.py,
# which also shows that without the warm-up the same frames do compile some).
add_executable(warm_up_probe warm_up_probe.cpp)
target_link_libraries(warm_up_probe PRIVATE pl_render pl_display pl_scene pl_warnings)
foreach(form default gles2 gles2_minimal)
  set(env "")
  set(label gl)
  if(form STREQUAL "gles2")
    set(env "MESA_GLES_VERSION_OVERRIDE=2.0")
    set(label gles2)
  elseif(form STREQUAL "gles2_minimal")
    set(env "PANOLIGHT_GL_DISABLE=gles3,grad,npot,derivatives")
    set(label gles2)
  endif()
  add_test(NAME render.warm_up_${form}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/warm_up_cli.py $<TARGET_FILE:warm_up_probe>
            ${CMAKE_SOURCE_DIR}/content/brick_room ${CMAKE_CURRENT_BINARY_DIR}/warm_up_${form})
  # The warm-up tests enable Mesa's disk cache, whose own threads TSan reports (mesa.tsan.supp);
  # the options are those of the tsan preset plus that file, and do nothing in other builds.
  list(APPEND env "TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1:suppressions=${CMAKE_CURRENT_SOURCE_DIR}/mesa.tsan.supp")
  set_tests_properties(render.warm_up_${form} PROPERTIES LABELS ${label} TIMEOUT 600 ENVIRONMENT "${env}")
endforeach()
