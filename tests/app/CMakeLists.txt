# Application tests: the gesture pipeline end to end (synthetic driver -> tracker -> gestures ->
# simulation), headless, no camera.
add_executable(app_tests GestureLapTest.cpp)
target_link_libraries(app_tests PRIVATE handdrive_app GTest::gtest_main handdrive_warnings)
target_compile_definitions(app_tests PRIVATE HANDDRIVE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(app_tests PROPERTIES LABELS e2e DISCOVERY_TIMEOUT 30)
