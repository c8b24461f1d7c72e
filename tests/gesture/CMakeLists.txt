# Gesture module tests: pure, no tracker, no camera, no GL.
add_executable(gesture_tests GestureTest.cpp ProfileTest.cpp)
target_link_libraries(gesture_tests PRIVATE handdrive_gesture GTest::gtest_main handdrive_warnings)
gtest_discover_tests(gesture_tests)
