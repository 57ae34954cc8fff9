# Tests: one folder per area, each with its own CMakeLists.txt. Everything runs under CTest.
# Labels: unit, gl, x11, gles2, sim (simulated-input runs), hwsim, fuzz, bench-quick, truth,
# long (a test that takes a minute or more).
# The POV-Ray truth cases, committed in tests/truth (rendered by scripts/make_truth.sh).
set(PANOLIGHT_TRUTH_DIR ${CMAKE_SOURCE_DIR}/tests/truth)
# Every folder by name: a folder renamed or lost is a configure error, not a quietly smaller suite.
foreach(d badcontent bench booth cli config content control deploy display fuzz geometry hwsim input kms render sim
          truth)
  add_subdirectory(${d})
endforeach()
