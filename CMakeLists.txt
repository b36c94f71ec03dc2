cmake_minimum_required(VERSION 3.25)
project(formflight VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Determinism contract: no fused multiply-add contraction and no fast-math, so that
# the same source gives the same bits on every x86-64 build of this project.
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off -fno-fast-math)

option(FORMFLIGHT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(FORMFLIGHT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

option(FORMFLIGHT_FUZZ "Build the libFuzzer targets of fuzz/ (clang++; instruments everything with ASan + UBSan)" OFF)
if(FORMFLIGHT_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ERFA REQUIRED IMPORTED_TARGET erfa)

set(FORMFLIGHT_ASSET_DIR "${CMAKE_CURRENT_SOURCE_DIR}/assets")

# formflight_declare_layer(NAME PATH LAYER...): the layer NAME (a folder or file of the source tree)
# may include the headers of the layers listed, and of no other. The layering check
# (tools/check_layering.py, ctest layering_check) reads the declarations from BUILD/layers.txt.
function(formflight_declare_layer name path)
  list(JOIN ARGN " " layers)
  set_property(GLOBAL APPEND PROPERTY FORMFLIGHT_LAYERS "${name} ${path} ${layers}")
endfunction()

add_subdirectory(sim)
add_subdirectory(render)
add_subdirectory(app)

get_property(FORMFLIGHT_LAYER_LINES GLOBAL PROPERTY FORMFLIGHT_LAYERS)
list(JOIN FORMFLIGHT_LAYER_LINES "\n" FORMFLIGHT_LAYER_TEXT)
file(CONFIGURE OUTPUT ${PROJECT_BINARY_DIR}/layers.txt CONTENT "${FORMFLIGHT_LAYER_TEXT}\n" @ONLY)

if(PROJECT_IS_TOP_LEVEL)
  include(CTest)
  if(BUILD_TESTING)
    add_subdirectory(tests)
    add_subdirectory(fuzz)
  endif()
  option(FORMFLIGHT_BENCHMARKS "Build the benchmarks in bench/" ON)
  if(FORMFLIGHT_BENCHMARKS)
    add_subdirectory(bench)
  endif()
endif()
