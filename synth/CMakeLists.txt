# handdrive_synth: the synthetic driver, videos of a person driving with exact per-frame ground truth
# (MotionFrame). A top-level library, not a tool, because besides the tests and benchmarks the game
# uses it at run time (game/app/DemoDriver, `--input demo`). OpenCV and handdrive_motion only: no tracker, no GL.
add_library(handdrive_synth
  BodyModel.cpp
  DriverHands.cpp
  Palette.cpp
  Scenario.cpp
  SynthConfig.cpp
  SyntheticDriver.cpp
)
target_include_directories(handdrive_synth PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(handdrive_synth
  PUBLIC handdrive_motion opencv_core opencv_imgproc
  PRIVATE opencv_imgcodecs handdrive_warnings)
