# app/: everything of formflight that is not physics (sim/) or drawing (render/). Each folder is one
# static library, cut where the third-party libraries are cut; main.cpp at the top is the program.
# docs/ARCHITECTURE.md draws the layers. Each library names the layers its files may include
# (LAYERS) and its third-party libraries (LIBRARIES); the layering_check test (tools/check_layering.py)
# holds the code to these lists and the lists to having no cycle.
pkg_check_modules(TOMLPLUSPLUS REQUIRED IMPORTED_TARGET tomlplusplus)
find_package(CLI11 REQUIRED)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
# `formflight paper` draws its figures with PLplot's cairo drivers (Debian libplplot-dev, plplot-driver-cairo).
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)
# Live mode: Boost.Beast and Boost.Asio for HTTP (header-only, Debian libboost-dev; docs/LIVE.md says
# why), libjpeg-turbo for the stream, GLFW for --window (with EGL, to hand the thread from the
# off-screen context to the window's).
find_package(Boost 1.74 REQUIRED)
pkg_check_modules(FORMFLIGHT_LIVE REQUIRED IMPORTED_TARGET libturbojpeg glfw3 egl)
find_package(Threads REQUIRED)

# formflight_app_library(NAME LAYERS layer... LIBRARIES target...): the library formflight_NAME of
# the sources in app/NAME/, linked to the libraries of its layers and to its third-party targets.
# The declared layers are written into BUILD/layers.txt for the layering check.
function(formflight_app_library name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "" "LAYERS;LIBRARIES")
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  add_library(formflight_${name} STATIC ${sources})
  target_include_directories(formflight_${name} PUBLIC ${PROJECT_SOURCE_DIR})
  set(targets ${ARG_LAYERS})
  list(TRANSFORM targets PREPEND formflight_)
  target_link_libraries(formflight_${name} PUBLIC ${targets} ${ARG_LIBRARIES})
  formflight_declare_layer(${name} app/${name} ${ARG_LAYERS})
endfunction()

formflight_app_library(io LAYERS sim)
formflight_app_library(interchange LAYERS sim render LIBRARIES PkgConfig::ERFA)
formflight_app_library(scenario LAYERS sim interchange LIBRARIES PkgConfig::TOMLPLUSPLUS)
target_compile_definitions(formflight_scenario PUBLIC FORMFLIGHT_DEFAULT_ASSET_DIR="${FORMFLIGHT_ASSET_DIR}")
formflight_app_library(run LAYERS sim io interchange scenario LIBRARIES Threads::Threads)
# The version that trajectory files name (only that file needs it: the others keep their cache keys).
set_source_files_properties(run/trajectory_output.cpp PROPERTIES COMPILE_DEFINITIONS FORMFLIGHT_VERSION="${PROJECT_VERSION}")
formflight_app_library(frames LAYERS sim render io scenario run LIBRARIES PkgConfig::FFMPEG Threads::Threads)
formflight_app_library(replay LAYERS sim render io scenario frames)
formflight_app_library(live LAYERS sim render io scenario frames replay
                       LIBRARIES PkgConfig::FORMFLIGHT_LIVE Boost::headers Threads::Threads)
formflight_app_library(paper LAYERS sim io scenario LIBRARIES PkgConfig::PLPLOT Threads::Threads)
formflight_app_library(sweep LAYERS sim io scenario run paper LIBRARIES PkgConfig::TOMLPLUSPLUS Threads::Threads)
formflight_app_library(bench LAYERS sim io scenario live LIBRARIES CLI11::CLI11)
formflight_app_library(cli LAYERS sim render io interchange scenario run frames replay live paper sweep bench
                       LIBRARIES CLI11::CLI11)

add_executable(formflight main.cpp)
# The binary sits at the top of the build tree: ./build/formflight.
set_target_properties(formflight PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(formflight PRIVATE formflight_cli)
formflight_declare_layer(main app/main.cpp cli)
