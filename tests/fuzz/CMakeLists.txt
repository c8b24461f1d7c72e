# libFuzzer targets, one per data-file loader (tests/fuzz/README.md). Built only with
# -DHANDDRIVE_FUZZ=ON and clang++-19 (tools/fuzz.sh configures build-fuzz/ that way); each target is
# also a CTest test that fuzzes briefly from its committed corpus, which is how tools/test.sh runs them.

set(HANDDRIVE_FUZZ_SECONDS 5 CACHE STRING "How long each target fuzzes in its CTest test, s")

# handdrive_add_fuzz_target(<name> SOURCES <loader sources...> [LIBS <libraries...>] [INCLUDES <dirs...>])
#   <name> is snake_case; its entry point is tests/fuzz/<name>/Fuzz<Name>.cpp (Name in PascalCase)
#   and its seed corpus tests/fuzz/<name>/corpus/. Makes the executable fuzz_<name> and the test
#   fuzz_<name>: HANDDRIVE_FUZZ_SECONDS of fuzzing, new inputs kept in build-fuzz/corpus/<name>/,
#   crashes written to build-fuzz/crashes/<name>/.
function(handdrive_add_fuzz_target name)
  cmake_parse_arguments(PARSE_ARGV 1 F "" "" "SOURCES;LIBS;INCLUDES")
  string(REPLACE "_" ";" words "${name}")
  set(pascal "")
  foreach(w IN LISTS words)
    string(SUBSTRING "${w}" 0 1 first)
    string(SUBSTRING "${w}" 1 -1 rest)
    string(TOUPPER "${first}" first)
    string(APPEND pascal "${first}${rest}")
  endforeach()
  set(entry ${CMAKE_CURRENT_SOURCE_DIR}/${name}/Fuzz${pascal}.cpp)
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/${name}/corpus)
  if(NOT EXISTS ${entry} OR NOT IS_DIRECTORY ${corpus})
    message(FATAL_ERROR "fuzz target ${name}: expected ${entry} and ${corpus}/")
  endif()
  add_executable(fuzz_${name} ${entry} ${F_SOURCES})
  target_include_directories(fuzz_${name} PRIVATE ${CMAKE_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/game ${F_INCLUDES})
  target_link_libraries(fuzz_${name} PRIVATE ${F_LIBS} handdrive_warnings)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  set(work ${CMAKE_BINARY_DIR}/corpus/${name})
  set(crashes ${CMAKE_BINARY_DIR}/crashes/${name})
  file(MAKE_DIRECTORY ${work} ${crashes})
  add_test(NAME fuzz_${name}
    COMMAND fuzz_${name} -max_total_time=${HANDDRIVE_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048
            -print_final_stats=1 -artifact_prefix=${crashes}/ ${work} ${corpus})
  set_tests_properties(fuzz_${name} PROPERTIES TIMEOUT 300)
endfunction()

handdrive_add_fuzz_target(drive_script
  SOURCES ${CMAKE_SOURCE_DIR}/game/sim/DriveScript.cpp ${CMAKE_SOURCE_DIR}/game/sim/Controls.cpp
  LIBS handdrive_common)
handdrive_add_fuzz_target(track
  SOURCES ${CMAKE_SOURCE_DIR}/game/sim/Track.cpp
  LIBS handdrive_common glm::glm)
handdrive_add_fuzz_target(car_settings
  SOURCES ${CMAKE_SOURCE_DIR}/game/sim/CarSettingsFile.cpp
  LIBS handdrive_common glm::glm)
handdrive_add_fuzz_target(input_config
  SOURCES ${CMAKE_SOURCE_DIR}/game/input/InputConfig.cpp
  LIBS handdrive_common glm::glm)
handdrive_add_fuzz_target(gesture_profile
  SOURCES ${CMAKE_SOURCE_DIR}/game/gesture/GestureProfile.cpp
  LIBS handdrive_common glm::glm)
handdrive_add_fuzz_target(motion_csv
  SOURCES ${CMAKE_SOURCE_DIR}/tracker/MotionCsv.cpp ${CMAKE_SOURCE_DIR}/tracker/MotionFrame.cpp)
handdrive_add_fuzz_target(telemetry_csv
  SOURCES ${CMAKE_SOURCE_DIR}/tools/synth/TelemetryCsv.cpp ${CMAKE_SOURCE_DIR}/game/sim/Controls.cpp
  LIBS handdrive_common)
handdrive_add_fuzz_target(motion_recording
  SOURCES ${CMAKE_SOURCE_DIR}/game/app/MotionRecording.cpp ${CMAKE_SOURCE_DIR}/game/sim/Controls.cpp
          ${CMAKE_SOURCE_DIR}/tracker/MotionFrame.cpp)
handdrive_add_fuzz_target(osc_decoder
  SOURCES ${CMAKE_SOURCE_DIR}/game/net/OscDecode.cpp ${CMAKE_SOURCE_DIR}/game/sim/Controls.cpp
          ${CMAKE_SOURCE_DIR}/tracker/MotionFrame.cpp
  LIBS PkgConfig::LIBLO)
handdrive_add_fuzz_target(controls_text
  SOURCES ${CMAKE_SOURCE_DIR}/game/sim/Controls.cpp)
# tinygltf and its stb_image are compiled here (gltf/TinyGltf.cpp) rather than linked from Debian's
# libtinygltf, so that libFuzzer sees their branches too.
handdrive_add_fuzz_target(gltf
  SOURCES ${CMAKE_SOURCE_DIR}/game/render/GltfLoader.cpp ${CMAKE_SOURCE_DIR}/game/render/ModelData.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/gltf/TinyGltf.cpp
  LIBS handdrive_common glm::glm nlohmann_json::nlohmann_json
  INCLUDES /usr/include/stb)
