# handdrive_sim: the vehicle simulation. Bullet and GLM only: no GL, no OpenCV, no clock, no devices.
add_library(handdrive_sim
  Controls.cpp
  CarSettingsFile.cpp
  Track.cpp
  LapTimer.cpp
  SpeedHold.cpp
  PedalLogic.cpp
  Powertrain.cpp
  Car.cpp
  Simulation.cpp
  Autopilot.cpp
  DriveScript.cpp
  Telemetry.cpp
  PeerCar.cpp
)
target_include_directories(handdrive_sim PUBLIC ${CMAKE_SOURCE_DIR}/game)
target_link_libraries(handdrive_sim
  PUBLIC PkgConfig::BULLET glm::glm nlohmann_json::nlohmann_json
  PRIVATE handdrive_common handdrive_warnings)
# Bit-identical trajectories need the compiler to keep our floating-point expressions as written.
target_compile_options(handdrive_sim PRIVATE -ffp-contract=off)
