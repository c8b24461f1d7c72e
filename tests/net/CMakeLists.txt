# Network tests: the OSC codec (pure) and the receiver and sender on loopback. No camera, no GL.
add_executable(net_tests OscCodecTest.cpp OscReceiverTest.cpp)
target_include_directories(net_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_link_libraries(net_tests PRIVATE handdrive_net GTest::gtest_main handdrive_warnings)
gtest_discover_tests(net_tests PROPERTIES LABELS net)

# With the real tools (liblo-tools: oscdump, oscsend) through the executable; skipped without them.
add_executable(net_interop_tests OscInteropTest.cpp)
target_include_directories(net_interop_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_link_libraries(net_interop_tests PRIVATE GTest::gtest_main handdrive_warnings)
# The windowed run gets the window tests' sanitizer environment (CMakeLists.txt) on its command line.
target_compile_definitions(net_interop_tests PRIVATE HANDDRIVE_EXE="$<TARGET_FILE:handdrive>" HANDDRIVE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                           HANDDRIVE_WINDOW_TEST_ENVIRONMENT="${HANDDRIVE_WINDOW_TEST_ENVIRONMENT}")
add_dependencies(net_interop_tests handdrive)
gtest_discover_tests(net_interop_tests PROPERTIES LABELS "net;interop" RUN_SERIAL TRUE)

# The gesture game's window with the network as its input (xvfb): it says where it listens.
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  add_test(NAME net_play_osc_window_xvfb
    COMMAND ${XVFB_RUN} -a $<TARGET_FILE:handdrive> play --input osc:39414 --max-frames 20 --width 320 --height 180 --no-vsync)
  set_tests_properties(net_play_osc_window_xvfb PROPERTIES ENVIRONMENT "${HANDDRIVE_WINDOW_TEST_ENVIRONMENT}" PASS_REGULAR_EXPRESSION "OSC: listening on UDP 127.0.0.1:39414" TIMEOUT 90 LABELS "net")
endif()

# The application's side: what the receiver holds turned into a tick's controls.
add_executable(net_app_tests NetworkControlsTest.cpp)
target_include_directories(net_app_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_link_libraries(net_app_tests PRIVATE handdrive_app GTest::gtest_main handdrive_warnings)
gtest_discover_tests(net_app_tests PROPERTIES LABELS net DISCOVERY_TIMEOUT 30)
