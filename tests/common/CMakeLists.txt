# Tests of game/common (handdrive_common). CliRun.h beside them is a helper the end-to-end tests of
# other folders share, not part of this target.
add_executable(common_tests
  TextFileTest.cpp
  JsonFileTest.cpp
)
target_link_libraries(common_tests PRIVATE handdrive_common GTest::gtest_main handdrive_warnings)
gtest_discover_tests(common_tests)

# Issue 11: every JSON data file goes through common/JsonFile.cpp, every glTF file through
# render/GltfLoader.cpp. This test fails if any other source calls a parser directly, so that a new
# loader cannot skip the guarded path (and its overflow, duplicate-key and depth checks) unnoticed.
add_test(NAME guarded_parsers_only
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/GuardedParsers.cmake)
