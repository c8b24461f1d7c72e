# Render module tests. Unit tests need no GL; the headless tests create an EGL surfaceless context
# (Mesa llvmpipe on machines without a GPU) and check what a person would see by pixel statistics.
add_executable(render_unit_tests
  CameraTest.cpp
  CarPoseTest.cpp
  GamepadMappingTest.cpp
  GltfLoaderTest.cpp
  HudFormatTest.cpp
  KeyboardDriverTest.cpp
  MeshBuilderTest.cpp
  ShaderLogTest.cpp
)
target_link_libraries(render_unit_tests PRIVATE handdrive_render handdrive_input GTest::gtest_main handdrive_warnings)
target_compile_definitions(render_unit_tests PRIVATE HANDDRIVE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(render_unit_tests)

add_executable(render_headless_tests
  HeadlessRenderTest.cpp
)
target_link_libraries(render_headless_tests PRIVATE handdrive_render PkgConfig::EPOXY GTest::gtest_main handdrive_warnings)
target_compile_definitions(render_headless_tests PRIVATE HANDDRIVE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(render_headless_tests PROPERTIES LABELS headless)
