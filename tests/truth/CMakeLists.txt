# tests/truth: the nine POV-Ray truth cases (docs/truth.md). The committed masks, scene files and
# photos are read by the geometry, render and bench tests through PANOLIGHT_TRUTH_DIR;
# truth_reproduces renders them again with scripts/make_truth.sh (Debian's povray) and checks
# that the masks come out identical pixel for pixel and the scene files byte for byte. It takes
# about a minute on two cores, hence the label `long` (it uses both: PROCESSORS 2).
add_test(NAME truth_reproduces
  COMMAND sh ${CMAKE_SOURCE_DIR}/scripts/make_truth.sh --threads 2 --out ${CMAKE_CURRENT_BINARY_DIR}/rendered
          --check ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(truth_reproduces PROPERTIES LABELS "truth;long" PROCESSORS 2 TIMEOUT 400 COST 60)
