# handdrive_synth: synthetic driver videos with exact per-frame ground truth, the accuracy scorer
# and the CamShift baseline. OpenCV and handdrive_tracker only.
add_library(handdrive_synth
  AccuracyScore.cpp
  BodyModel.cpp
  CamShiftBaseline.cpp
  Palette.cpp
  Scenario.cpp
  SizeArg.cpp
  SynthConfig.cpp
  SyntheticDriver.cpp
)
target_include_directories(handdrive_synth PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(handdrive_synth
  PUBLIC handdrive_tracker opencv_core opencv_imgproc
  PRIVATE opencv_imgcodecs opencv_video handdrive_warnings)

add_executable(handdrive-synth SynthMain.cpp)
target_link_libraries(handdrive-synth PRIVATE handdrive_synth opencv_videoio opencv_imgcodecs CLI11::CLI11 handdrive_warnings)

add_executable(handdrive-score ScoreMain.cpp)
target_link_libraries(handdrive-score PRIVATE handdrive_synth CLI11::CLI11 handdrive_warnings)
