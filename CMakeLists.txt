cmake_minimum_required(VERSION 3.25)
project(HandDrive VERSION 0.1 LANGUAGES CXX)

# HandDrive: a car driven by bare hands in front of one webcam.
# Every dependency comes from Debian packages (see tools/setup.sh); nothing is downloaded here.

set(CMAKE_CXX_STANDARD 23)  # std::expected for results that can fail
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HANDDRIVE_WERROR "Treat warnings as errors (CI turns this on)" OFF)
option(HANDDRIVE_BUILD_TESTS "Build the tests and benchmarks" ON)
option(HANDDRIVE_FUZZ "Build only the libFuzzer targets of tests/fuzz (clang++-19; tools/fuzz.sh sets this up)" OFF)
option(HANDDRIVE_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer (tools/test.sh --sanitize)" OFF)

if(HANDDRIVE_SANITIZE)
  # Every target, tests and tools included, so a fault anywhere stops the test that hit it:
  # undefined behaviour aborts instead of printing and going on.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
# The windowed tests under xvfb run with LeakSanitizer off (ASan's other checks and UBSan stay on):
# the GLX vendor library, opened by libglvnd and closed again at exit, leaves two 56-byte blocks
# whose allocation stacks point into the unloaded module, so no suppression can name them.
# Headless (EGL) runs keep leak detection. Without the sanitizers it only marks the windowed tests.
set(HANDDRIVE_WINDOW_TEST_ENVIRONMENT "HANDDRIVE_WINDOW_TEST=1")
if(HANDDRIVE_SANITIZE)
  set(HANDDRIVE_WINDOW_TEST_ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:strict_string_checks=1")
endif()

# One warning set for every target of the project. Third-party headers are included as SYSTEM.
add_library(handdrive_warnings INTERFACE)
target_compile_options(handdrive_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(HANDDRIVE_WERROR)
  target_compile_options(handdrive_warnings INTERFACE -Werror)
endif()

# ---------------------------------------------------------------------------------------------
# Fuzz build (tests/fuzz/README.md): only the loaders the fuzz targets need, every file instrumented
# for libFuzzer with ASan and UBSan. It stops here, before the game's own dependencies.
# ---------------------------------------------------------------------------------------------
if(HANDDRIVE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "HANDDRIVE_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++-19, or run tools/fuzz.sh")
  endif()
  find_package(glm REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(LIBLO REQUIRED IMPORTED_TARGET liblo)  # the OSC decoder's target
  add_compile_options(-g -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
  add_subdirectory(game/common)
  enable_testing()
  add_subdirectory(tests/fuzz)
  return()
endif()

# ---------------------------------------------------------------------------------------------
# Dependencies
# ---------------------------------------------------------------------------------------------
find_package(PkgConfig REQUIRED)
# Debian's Bullet CMake config is broken (relative include paths); its pkg-config file works.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet)
find_package(glm REQUIRED)
find_package(glfw3 3.3 REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio objdetect video)
find_package(TinyGLTF REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(LIBLO REQUIRED IMPORTED_TARGET liblo)  # Open Sound Control (game/net)
# stb (PNG read/write for screenshots and textures), linked directly rather than through imgui or tinygltf.
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

# Where the run-time data lives; the executable also accepts --data-dir.
set(HANDDRIVE_DATA_DIR "${CMAKE_SOURCE_DIR}")

# ---------------------------------------------------------------------------------------------
# Modules (dependency direction: common -> sim -> input, render -> platform -> app; tracker, synth, net -> app; never back)
# ---------------------------------------------------------------------------------------------
add_subdirectory(tracker)
add_subdirectory(synth)
add_subdirectory(game/common)
add_subdirectory(game/sim)
add_subdirectory(game/input)
add_subdirectory(game/gesture)
add_subdirectory(game/net)
add_subdirectory(game/render)
add_subdirectory(game/platform)
add_subdirectory(tools/synth)
add_subdirectory(tools/label)
add_subdirectory(tools/assets)
add_subdirectory(game/app)

if(HANDDRIVE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
  add_subdirectory(tools/bench)
endif()
