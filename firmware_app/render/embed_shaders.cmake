# embed_shaders.cmake: run as `cmake -DOUT=... -DSHADERS="a|b" -P embed_shaders.cmake`. Writes a
# header with every shaders/*.glsl file as a raw string, so the kiosk binary needs no shader
# files at run time (no install path to get wrong, no file to go missing on the SD card).
set(text "// Generated from shaders/*.glsl by embed_shaders.cmake. Do not edit.\n#pragma once\n")
string(APPEND text "namespace pl {\nstruct EmbeddedShader { const char* name; const char* source; };\n")
string(APPEND text "inline constexpr EmbeddedShader kEmbeddedShaders[] = {\n")
string(REPLACE "|" ";" SHADERS "${SHADERS}")
foreach(f ${SHADERS})
  get_filename_component(name ${f} NAME)
  file(READ ${f} body)
  string(APPEND text "    {\"${name}\", R\"pl_glsl(${body})pl_glsl\"},\n")
endforeach()
string(APPEND text "};\n} // namespace pl\n")
file(WRITE ${OUT}.tmp "${text}")
file(COPY_FILE ${OUT}.tmp ${OUT} ONLY_IF_DIFFERENT)
