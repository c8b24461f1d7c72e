# Network tests: the OSC codec (pure) and the receiver and sender on loopback. No camera, no GL.
add_executable(net_tests OscCodecTest.cpp OscReceiverTest.cpp)
target_link_libraries(net_tests PRIVATE handdrive_net GTest::gtest_main handdrive_warnings)
gtest_discover_tests(net_tests PROPERTIES LABELS net)
