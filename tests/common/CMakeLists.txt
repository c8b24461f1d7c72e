# Tests of game/common (handdrive_common). CliRun.h beside them is a helper the end-to-end tests of
# other folders share, not part of this target.
add_executable(common_tests
  TextFileTest.cpp
)
target_link_libraries(common_tests PRIVATE handdrive_common GTest::gtest_main handdrive_warnings)
gtest_discover_tests(common_tests)
