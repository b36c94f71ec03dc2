# app/: the command line, scenario files, output files. formflight_app_core holds
# everything but main() so that tests can drive it.
pkg_check_modules(TOMLPLUSPLUS REQUIRED IMPORTED_TARGET tomlplusplus)
find_package(CLI11 REQUIRED)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)

add_subdirectory(interchange)

file(GLOB FORMFLIGHT_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM FORMFLIGHT_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(formflight_app_core STATIC ${FORMFLIGHT_APP_SOURCES})
target_include_directories(formflight_app_core PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(formflight_app_core PUBLIC FORMFLIGHT_DEFAULT_ASSET_DIR="${FORMFLIGHT_ASSET_DIR}")
# The version that trajectory files name (only that file needs it: the others keep their cache keys).
set_source_files_properties(trajectory_output.cpp PROPERTIES COMPILE_DEFINITIONS FORMFLIGHT_VERSION="${PROJECT_VERSION}")
find_package(Threads REQUIRED)
target_link_libraries(formflight_app_core PUBLIC formflight_sim formflight_interchange formflight_render PkgConfig::TOMLPLUSPLUS CLI11::CLI11 PkgConfig::FFMPEG Threads::Threads)

add_executable(formflight main.cpp)
# The binary sits at the top of the build tree: ./build/formflight.
set_target_properties(formflight PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
add_subdirectory(sweep)
target_link_libraries(formflight PRIVATE formflight_app_core formflight_sweep)

# `formflight paper` draws its figures with PLplot's cairo drivers (Debian libplplot-dev, plplot-driver-cairo).
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)
target_link_libraries(formflight_app_core PUBLIC PkgConfig::PLPLOT)
# Live mode (app/live_*): Boost.Beast and Boost.Asio for HTTP (header-only, Debian libboost-dev;
# docs/LIVE.md says why), libjpeg-turbo for the stream, GLFW for --window (with EGL, to hand the
# thread from the off-screen context to the window's).
find_package(Boost 1.74 REQUIRED)
pkg_check_modules(FORMFLIGHT_LIVE REQUIRED IMPORTED_TARGET libturbojpeg glfw3 egl)
target_link_libraries(formflight_app_core PUBLIC PkgConfig::FORMFLIGHT_LIVE Boost::headers)
