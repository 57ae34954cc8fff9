# firmware_app/render: the GLES renderer (library pl_render). Image loading (OpenImageIO),
# panorama textures and tiles, the view pass, the light map pass, the bench blit.
file(GLOB PL_SHADER_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/shaders/*.glsl)
set(PL_EMBEDDED_SHADERS ${CMAKE_BINARY_DIR}/generated/render/embedded_shaders.h)
string(REPLACE ";" "|" PL_SHADER_LIST "${PL_SHADER_FILES}")
add_custom_command(OUTPUT ${PL_EMBEDDED_SHADERS}
  COMMAND ${CMAKE_COMMAND} -DOUT=${PL_EMBEDDED_SHADERS} "-DSHADERS=${PL_SHADER_LIST}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  DEPENDS ${PL_SHADER_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  COMMENT "Embedding shaders/*.glsl" VERBATIM)

# OpenImageIO's imported target lists /usr/include/opencv4, which Debian's libopenimageio-dev
# does not need and which is absent without libopencv-dev: use its library and headers directly.
get_target_property(pl_oiio_includes OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
list(FILTER pl_oiio_includes EXCLUDE REGEX "opencv")
get_target_property(pl_oiio_libs OpenImageIO::OpenImageIO INTERFACE_LINK_LIBRARIES)
add_library(pl_oiio INTERFACE)
target_include_directories(pl_oiio SYSTEM INTERFACE ${pl_oiio_includes})
find_library(PL_OIIO_LIBRARY OpenImageIO REQUIRED)
target_link_libraries(pl_oiio INTERFACE ${PL_OIIO_LIBRARY} ${pl_oiio_libs})

add_library(pl_render STATIC
  ${PL_EMBEDDED_SHADERS}
  gl_program.cpp image_load.cpp exr_header_check.cpp texture_tiles.cpp camera.cpp view_pass.cpp view_mesh.cpp lightmap_pass.cpp
  blit_pass.cpp renderer.cpp)
target_link_libraries(pl_render PUBLIC pl_display pl_geometry glm::glm PRIVATE pl_warnings pl_base pl_oiio)
target_include_directories(pl_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_BINARY_DIR}/generated)
