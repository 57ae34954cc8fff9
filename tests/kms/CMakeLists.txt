# tests/kms: the KMS backend's choices and state machines on fake data (no /dev/dri needed).
add_executable(test_kms test_kms_device.cpp test_kms_modeset.cpp test_kms_flip.cpp test_kms_hotplug.cpp test_kms_watch.cpp)
target_link_libraries(test_kms PRIVATE pl_kms_logic pl_warnings GTest::gtest_main)
gtest_discover_tests(test_kms PROPERTIES LABELS unit)
