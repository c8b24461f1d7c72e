# handdrive_platform: the desktop platform layer (GLFW), kept apart from the renderer the way Dear ImGui
# keeps imgui_impl_glfw apart from its GL backend: window and OpenGL 3.3 context creation, the event
# loop, and the device polling (keys -> DriveKeys / GameKey, gamepad -> GamepadReading) that feeds
# the pure input logic in game/input. The renderer only sees the window as a GlContext.
add_library(handdrive_platform
  GlfwWindow.cpp
)
target_include_directories(handdrive_platform PUBLIC ${CMAKE_SOURCE_DIR}/game)
target_link_libraries(handdrive_platform
  PUBLIC handdrive_render handdrive_input   # GlContext (render/GlContext.h); DriveKeys, KeyBindings, GamepadReading
  PRIVATE glfw PkgConfig::EPOXY handdrive_warnings)  # epoxy's GL header stands in for the system one GLFW would include
