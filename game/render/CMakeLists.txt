# handdrive_render: OpenGL 3.3 core rendering (into a GLFW window or headless EGL), glTF assets, HUD.
# The CPU side (glTF parsing, procedural meshes, cameras) needs no GL context and is unit-tested
# without one; everything that touches GL goes through libepoxy, which serves both GLFW and EGL.
add_library(handdrive_render
  Camera.cpp
  CarPose.cpp
  DebugLines.cpp
  EglContext.cpp
  GltfLoader.cpp
  GameScene.cpp
  GltfWriter.cpp
  GpuModel.cpp
  Hud.cpp
  ImageIo.cpp
  MeshBuilder.cpp
  ModelData.cpp
  PictureInPicture.cpp
  Renderer.cpp
  Shader.cpp
  TrackMesh.cpp
  VirtualPerson.cpp
)
target_include_directories(handdrive_render PUBLIC ${CMAKE_SOURCE_DIR}/game)
# glfw stays PRIVATE here for one reason only: Hud.cpp starts Dear ImGui's GLFW backend
# (ImGui_ImplGlfw_*, inside Debian's libimgui.a) on the GLFWwindow* it is handed, so the pause menu gets
# the mouse and keyboard. The window itself, its events and all game input polling live in
# game/platform (handdrive_platform); nothing in this library calls GLFW directly.
target_link_libraries(handdrive_render
  PUBLIC handdrive_sim glm::glm
  PRIVATE handdrive_common TinyGLTF::TinyGLTF PkgConfig::EPOXY PkgConfig::IMGUI PkgConfig::STB glfw handdrive_warnings)
