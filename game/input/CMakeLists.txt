# handdrive_input: pure input logic (keyboard steering ramp, gamepad dead zones) -> Controls.
# No GLFW here: the device polling that feeds it lives in game/platform/GlfwWindow.cpp.
add_library(handdrive_input
  GamepadMapping.cpp
  InputConfig.cpp
  KeyboardDriver.cpp
)
target_include_directories(handdrive_input PUBLIC ${CMAKE_SOURCE_DIR}/game)
target_link_libraries(handdrive_input PUBLIC handdrive_sim PRIVATE handdrive_common nlohmann_json::nlohmann_json handdrive_warnings)
