# Display tests: the X11 backend under Xvfb (label x11): a window's framebuffer read back must
# equal the headless render of the same view. Also run with MESA_GLES_VERSION_OVERRIDE=2.0.
add_executable(compare_png compare_png.cpp)
target_link_libraries(compare_png PRIVATE pl_render pl_warnings)
if(X11_FOUND)
  find_program(PL_XVFB Xvfb)
  add_test(NAME display.x11_screenshot_matches_headless
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/x11_screenshot.sh $<TARGET_FILE:panolight> $<TARGET_FILE:compare_png>
            ${CMAKE_CURRENT_BINARY_DIR}/x11)
  set_tests_properties(display.x11_screenshot_matches_headless PROPERTIES LABELS "gl;x11" TIMEOUT 120)
  add_test(NAME gles2.display.x11_screenshot_matches_headless
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/x11_screenshot.sh $<TARGET_FILE:panolight> $<TARGET_FILE:compare_png>
            ${CMAKE_CURRENT_BINARY_DIR}/x11_gles2)
  set_tests_properties(gles2.display.x11_screenshot_matches_headless PROPERTIES LABELS "gl;x11;gles2" TIMEOUT 120
    ENVIRONMENT "MESA_GLES_VERSION_OVERRIDE=2.0")
endif()
