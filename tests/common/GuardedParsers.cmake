# Fails (exit code 1, one line per offence) if a source outside the one guarded reader calls a
# parser directly. Run by CTest as guarded_parsers_only:  cmake -DSOURCE_DIR=<repo> -P GuardedParsers.cmake
#
#   nlohmann-json: json::parse, json::accept, sax_parse, operator>> into a json, from_cbor/msgpack/...
#                  only in game/common/JsonFile.cpp (parseJson, readJsonFile)
#   tinygltf:      Load*From* only in game/render/GltfLoader.cpp (loadGltf, loadGltfFromMemory)
cmake_minimum_required(VERSION 3.25)
if(NOT SOURCE_DIR)
  message(FATAL_ERROR "pass -DSOURCE_DIR=<repository root>")
endif()
set(rules
  "json::parse|json::accept|sax_parse|json::from_(cbor|msgpack|ubjson|bson|bjdata)|>> *json\\b|operator>>\\(.*json"
  "game/common/JsonFile.cpp"
  "LoadASCIIFrom(File|String)|LoadBinaryFrom(File|Memory)"
  "game/render/GltfLoader.cpp")
file(GLOB_RECURSE sources RELATIVE "${SOURCE_DIR}"
  "${SOURCE_DIR}/game/*.cpp" "${SOURCE_DIR}/game/*.h"
  "${SOURCE_DIR}/tracker/*.cpp" "${SOURCE_DIR}/tracker/*.h"
  "${SOURCE_DIR}/synth/*.cpp" "${SOURCE_DIR}/synth/*.h"
  "${SOURCE_DIR}/tools/*.cpp" "${SOURCE_DIR}/tools/*.h"
  "${SOURCE_DIR}/tests/fuzz/*.cpp")
set(offences 0)
list(LENGTH rules n)
math(EXPR last "${n} - 1")
foreach(src IN LISTS sources)
  file(STRINGS "${SOURCE_DIR}/${src}" lines)
  foreach(i RANGE 0 ${last} 2)
    math(EXPR j "${i} + 1")
    list(GET rules ${i} pattern)
    list(GET rules ${j} allowed)
    if(src STREQUAL allowed)
      continue()
    endif()
    foreach(line IN LISTS lines)
      # Comments may name the functions (this check's own documentation does).
      string(REGEX REPLACE "//.*$" "" code "${line}")
      if(code MATCHES "${pattern}")
        message("${src}: calls a parser directly (${CMAKE_MATCH_0}); read data files through ${allowed}")
        math(EXPR offences "${offences} + 1")
      endif()
    endforeach()
  endforeach()
endforeach()
if(offences GREATER 0)
  message(FATAL_ERROR "${offences} direct parser call(s) outside the guarded readers")
endif()
list(LENGTH sources count)
message("guarded parsers only: ${count} sources checked")
