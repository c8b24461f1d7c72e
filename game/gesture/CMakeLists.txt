# handdrive_gesture: tracked motion to driving Controls (wheel, pedal zones, shape buttons,
# failsafe). Plain C++: reads MotionFrame (handdrive_motion), writes Controls; no OpenCV, GL or
# Bullet in its headers, no clock, no device.
add_library(handdrive_gesture
  OneEuroFilter.cpp
  SteeringWheel.cpp
  PedalZones.cpp
  HandButtons.cpp
  GestureControls.cpp
  GestureProfile.cpp
  Calibration.cpp
  DriverIntent.cpp
)
target_include_directories(handdrive_gesture PUBLIC ${CMAKE_SOURCE_DIR}/game)
target_link_libraries(handdrive_gesture PUBLIC handdrive_motion handdrive_input handdrive_sim PRIVATE handdrive_warnings)
