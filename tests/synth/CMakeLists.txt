add_executable(synth_tests
  SyntheticDriverTest.cpp
  SynthCliTest.cpp
)
target_link_libraries(synth_tests PRIVATE handdrive_synth opencv_imgproc GTest::gtest_main handdrive_warnings)
target_compile_definitions(synth_tests PRIVATE HANDDRIVE_SYNTH_EXE="$<TARGET_FILE:handdrive-synth>")
add_dependencies(synth_tests handdrive-synth)
gtest_discover_tests(synth_tests)
