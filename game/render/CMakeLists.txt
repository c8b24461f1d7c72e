# handdrive_render: OpenGL 3.3 core rendering (GLFW windows and headless EGL), glTF assets, HUD.
# The CPU side (glTF parsing, procedural meshes, cameras) needs no GL context and is unit-tested
# without one; everything that touches GL goes through libepoxy, which serves both GLFW and EGL.
add_library(handdrive_render
  Camera.cpp
  CarPose.cpp
  DebugLines.cpp
  EglContext.cpp
  GlfwWindow.cpp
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
  VirtualPerson.cpp
)
target_include_directories(handdrive_render PUBLIC ${CMAKE_SOURCE_DIR}/game)
target_link_libraries(handdrive_render
  PUBLIC handdrive_sim handdrive_input glm::glm
  PRIVATE TinyGLTF::TinyGLTF PkgConfig::EPOXY PkgConfig::IMGUI glfw handdrive_warnings)
# Debian's libimgui.a pulls in stb through pkg-config; tinygltf carries its own stb.
