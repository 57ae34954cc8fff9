# tests/sim: the simulated-input runs. Mock scripts drive `panolight run` headless on the fixed
# clock; check_sim.py asserts on the trace and the screenshots, check_reload.py on SIGHUP
# reloading the config (label `sim`).
foreach(s turn_both_ways press_axis idle_demo takeover lost_regained time_of_day)
  add_test(NAME sim_${s}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_sim.py $<TARGET_FILE:panolight> ${s}
            ${CMAKE_CURRENT_BINARY_DIR}/out)
  set_tests_properties(sim_${s} PROPERTIES LABELS sim TIMEOUT 600)
endforeach()

# SIGHUP reloads the config file of a running player (check_reload.py): live keys, a bad file,
# a missing device named by the reloaded file.
foreach(c live bad device)
  add_test(NAME sim_reload_${c}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_reload.py $<TARGET_FILE:panolight> ${c})
  set_tests_properties(sim_reload_${c} PROPERTIES LABELS sim TIMEOUT 300)
endforeach()

# The config's [log] level applies; -v / -q on the command line win.
add_test(NAME sim_log_level
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_log_level.sh $<TARGET_FILE:panolight> ${CMAKE_CURRENT_BINARY_DIR}/log_level)
set_tests_properties(sim_log_level PROPERTIES LABELS sim TIMEOUT 120)
