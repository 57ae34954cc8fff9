# tests/badcontent: the bad-content corpus (files/, expect.tsv) run through the real panolight
# binary, one CTest test per bad file (label unit), and the faults it must survive (faults.py,
# label sim: simulated clock, headless display).
find_package(Python3 REQUIRED COMPONENTS Interpreter)

file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/expect.tsv pl_bad_rows)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/expect.tsv)
foreach(row ${pl_bad_rows})
  if(row MATCHES "^#" OR row STREQUAL "")
    continue()
  endif()
  string(REPLACE "\t" ";" cols "${row}")
  list(GET cols 0 bad_file)
  list(GET cols 1 bad_command)
  add_test(NAME badcontent.${bad_command}.${bad_file}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_badcontent.py
                   --panolight $<TARGET_FILE:panolight> --only ${bad_file} --command ${bad_command})
  set_tests_properties(badcontent.${bad_command}.${bad_file} PROPERTIES LABELS unit TIMEOUT 180)
endforeach()

foreach(fault sigterm sighup_bad trace_full screenshot_full input_lost)
  add_test(NAME fault.${fault}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/faults.py
                   --panolight $<TARGET_FILE:panolight> --case ${fault})
  set_tests_properties(fault.${fault} PROPERTIES LABELS sim TIMEOUT 300)
endforeach()
