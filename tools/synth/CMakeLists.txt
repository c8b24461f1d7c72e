# handdrive_synth_tools: what only the tests, benchmarks and the two programs below need beside the
# synthetic driver (synth/, handdrive_synth): the accuracy scorer, the CamShift baseline behind
# TrackerUnderTest, "WxH" size arguments and the tools' command-line conventions (ToolCli.h).
add_library(handdrive_synth_tools
  AccuracyScore.cpp
  CamShiftBaseline.cpp
  SizeArg.cpp
)
target_include_directories(handdrive_synth_tools PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(handdrive_synth_tools
  PUBLIC handdrive_motion opencv_core opencv_imgproc
  PRIVATE opencv_video handdrive_warnings)

# handdrive_synth_perform: the generator performing a recorded drive (--perform): the telemetry
# reader and the person who turns its controls into hand motion with the game's DriverIntent. Apart
# from handdrive_synth_tools because it links the gesture module (a tool may link game libraries;
# synth/ may not).
add_library(handdrive_synth_perform
  TelemetryCsv.cpp
  PerformedDrive.cpp
)
target_include_directories(handdrive_synth_perform PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(handdrive_synth_perform PUBLIC handdrive_synth handdrive_gesture handdrive_sim PRIVATE handdrive_warnings)

add_executable(handdrive-synth SynthMain.cpp)
target_link_libraries(handdrive-synth PRIVATE handdrive_synth handdrive_synth_tools handdrive_synth_perform handdrive_tracker
  opencv_videoio opencv_imgcodecs CLI11::CLI11 handdrive_warnings)

add_executable(handdrive-score ScoreMain.cpp)
target_link_libraries(handdrive-score PRIVATE handdrive_synth_tools handdrive_tracker CLI11::CLI11 handdrive_warnings)
