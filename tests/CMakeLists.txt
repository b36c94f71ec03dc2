# The tests mirror the layers (docs/ARCHITECTURE.md): tests/sim/ and tests/render/ test the
# libraries of sim/ and render/, tests/app/LIB/ the app library LIB in process, tests/cli/ start the
# built binary (only they, and tests/long/, depend on it), tests/support/ holds the shared helpers,
# tests/data/ the golden images and replay hashes. Every test_*.cpp is one GoogleTest executable
# that links the formflight libraries whose headers it includes (directly or through support/
# headers) and no other. tests/long/ is the "long" label, which CI runs only in its release pass
# (ctest --test-dir build -L long); everything else is "fast" unless it says otherwise.
find_package(GTest REQUIRED)
pkg_check_modules(GEOGRAPHICLIB REQUIRED IMPORTED_TARGET geographiclib)
# support/video_decoder.hpp decodes MP4s with FFmpeg directly.
pkg_check_modules(TEST_FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil)

# The libraries that SOURCE uses: formflight_X for each app/X/, sim/ or render/ header it includes,
# directly or through tests/support/ headers, and FFmpeg for <libav...> headers.
function(formflight_test_libraries source out)
  set(pending ${source})
  set(seen "")
  set(libraries "")
  while(pending)
    list(POP_FRONT pending file)
    if(file IN_LIST seen)
      continue()
    endif()
    list(APPEND seen ${file})
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
    file(STRINGS ${file} lines REGEX "^#include [\"<]")
    foreach(line IN LISTS lines)
      string(REGEX REPLACE "^#include \"([^\"]+)\".*" "\\1" header "${line}")
      if(NOT line MATCHES "^#include \"")
        set(header "")
      endif()
      if(header MATCHES "^support/")
        list(APPEND pending ${CMAKE_CURRENT_SOURCE_DIR}/${header})
      elseif(header MATCHES "^app/([a-z_]+)/")
        list(APPEND libraries formflight_${CMAKE_MATCH_1})
      elseif(header MATCHES "^(sim|render)/")
        list(APPEND libraries formflight_${CMAKE_MATCH_1})
      elseif(line MATCHES "^#include <libav")
        list(APPEND libraries PkgConfig::TEST_FFMPEG)
      endif()
    endforeach()
  endwhile()
  list(REMOVE_DUPLICATES libraries)
  set(${out} ${libraries} PARENT_SCOPE)
endfunction()

# formflight_add_tests(FOLDER LABEL TIMEOUT [ALLOWED lib...] [BINARY]): one test per FOLDER/test_*.cpp.
# ALLOWED: the only formflight libraries the folder's tests may use (a configure error otherwise).
# BINARY: the tests start the built program (FORMFLIGHT_BINARY) and so depend on it.
function(formflight_add_tests folder label timeout)
  cmake_parse_arguments(PARSE_ARGV 3 ARG "BINARY" "" "ALLOWED")
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/test_*.cpp)
  foreach(source IN LISTS sources)
    get_filename_component(name ${source} NAME_WE)
    if(label STREQUAL "long")
      set(name "long_${name}")
    endif()
    formflight_test_libraries(${source} libraries)
    if(ARG_ALLOWED)
      foreach(library IN LISTS libraries)
        if(NOT library IN_LIST ARG_ALLOWED)
          message(FATAL_ERROR "${source}: tests in tests/${folder}/ may use only ${ARG_ALLOWED}, not ${library}")
        endif()
      endforeach()
    endif()
    add_executable(${name} ${source})
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR})
    target_compile_definitions(${name} PRIVATE FORMFLIGHT_ASSET_DIR="${FORMFLIGHT_ASSET_DIR}")
    target_link_libraries(${name} PRIVATE ${libraries} GTest::gtest GTest::gtest_main PkgConfig::GEOGRAPHICLIB
                                          PkgConfig::ERFA Eigen3::Eigen)
    if(ARG_BINARY)
      target_compile_definitions(${name} PRIVATE FORMFLIGHT_BINARY="$<TARGET_FILE:formflight>")
      add_dependencies(${name} formflight)
    endif()
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES LABELS ${label} TIMEOUT ${timeout})
  endforeach()
endfunction()

formflight_add_tests(sim fast 300 ALLOWED formflight_sim)
formflight_add_tests(render fast 300 ALLOWED formflight_sim formflight_render)
foreach(library IN ITEMS io interchange scenario run frames replay live paper sweep bench)
  formflight_add_tests(app/${library} fast 300)
endforeach()
formflight_add_tests(cli fast 300 BINARY)
formflight_add_tests(long long 7200 BINARY)

# test_sim_objects reads the built library with nm and objdump: label "objects" as well, which the
# sanitized pass (tools/ci_reliability.sh) skips, as its archive is another compiler's.
set_tests_properties(test_sim_objects PROPERTIES LABELS "fast;objects")
target_compile_definitions(test_sim_objects PRIVATE FORMFLIGHT_SIM_LIBRARY="$<TARGET_FILE:formflight_sim>")
add_dependencies(test_sim_objects formflight_sim)
# The Slurm and GNU parallel campaign tests start external programs (a real single-node cluster).
set_tests_properties(test_sweep_cluster PROPERTIES LABELS cluster TIMEOUT 600
                     ENVIRONMENT "FORMFLIGHT_SLURM_CLUSTER_SCRIPT=${PROJECT_SOURCE_DIR}/tools/slurm_test_cluster.sh")

# Designed to fail: the hostile-client suite's slow-client check against a server whose request
# deadline the test's own build raises to a minute (FORMFLIGHT_HOSTILE_RAISED_LIMIT).
add_executable(test_live_hostile_raised ${CMAKE_CURRENT_SOURCE_DIR}/app/live/test_live_hostile.cpp)
target_include_directories(test_live_hostile_raised PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_live_hostile_raised PRIVATE formflight_live GTest::gtest GTest::gtest_main)
target_compile_definitions(test_live_hostile_raised PRIVATE FORMFLIGHT_HOSTILE_RAISED_LIMIT FORMFLIGHT_ASSET_DIR="${FORMFLIGHT_ASSET_DIR}")
add_test(NAME test_live_hostile_raised COMMAND test_live_hostile_raised --gtest_filter=LiveHostile.SlowClients*)
set_tests_properties(test_live_hostile_raised PROPERTIES LABELS fast TIMEOUT 120 WILL_FAIL TRUE)

# The live mode's end-to-end tests: headless Chromium (label "browser"; packages chromium and
# chromium-driver) and a window under Xvfb (label "window"; xvfb, xauth, xdotool). `tools/setup.sh
# --tests` installs those packages and configures with FORMFLIGHT_REQUIRE_E2E=ON, so that in CI a
# missing program is a configure error rather than a test that silently does not exist.
option(FORMFLIGHT_REQUIRE_E2E "fail the configuration when the end-to-end tests' programs are missing" OFF)
find_program(FORMFLIGHT_CHROMIUM chromium)
find_program(FORMFLIGHT_CHROMEDRIVER chromedriver)
find_package(Python3 COMPONENTS Interpreter)
if(FORMFLIGHT_CHROMIUM AND FORMFLIGHT_CHROMEDRIVER AND Python3_Interpreter_FOUND)
  add_test(NAME browser_live COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/e2e/live_browser.py
           --formflight $<TARGET_FILE:formflight> --chromium ${FORMFLIGHT_CHROMIUM} --chromedriver ${FORMFLIGHT_CHROMEDRIVER})
  set_tests_properties(browser_live PROPERTIES LABELS browser TIMEOUT 300)
elseif(FORMFLIGHT_REQUIRE_E2E)
  message(FATAL_ERROR "FORMFLIGHT_REQUIRE_E2E: chromium, chromedriver or python3 not found (tools/setup.sh --tests installs them)")
endif()
# `formflight live --window` under a virtual X server (label "window"; packages xvfb, xauth, xdotool).
find_program(FORMFLIGHT_XVFB_RUN xvfb-run)
find_program(FORMFLIGHT_XDOTOOL xdotool)
if(FORMFLIGHT_XVFB_RUN AND FORMFLIGHT_XDOTOOL AND Python3_Interpreter_FOUND)
  add_test(NAME window_live COMMAND ${FORMFLIGHT_XVFB_RUN} -a -s "-screen 0 1400x900x24" ${Python3_EXECUTABLE}
           ${CMAKE_CURRENT_SOURCE_DIR}/e2e/live_window.py --formflight $<TARGET_FILE:formflight>)
  set_tests_properties(window_live PROPERTIES LABELS window TIMEOUT 300)
elseif(FORMFLIGHT_REQUIRE_E2E)
  message(FATAL_ERROR "FORMFLIGHT_REQUIRE_E2E: xvfb-run, xdotool or python3 not found (tools/setup.sh --tests installs them)")
endif()

# Trajectory files read by other readers (label "interop"): the OEMs by an independent checker
# written from the CCSDS standard's text (python3), the CZML by CesiumJS under node (the npm
# package `cesium`, installed into BUILD/cesium by `tools/setup.sh --tests`).
if(Python3_Interpreter_FOUND)
  add_test(NAME interop_oem COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/interop/interchange_interop.py
           --formflight $<TARGET_FILE:formflight> oem)
  set_tests_properties(interop_oem PROPERTIES LABELS interop TIMEOUT 300 ENVIRONMENT SOURCE_DATE_EPOCH=0)
endif()
find_program(FORMFLIGHT_NODE node)
set(FORMFLIGHT_CESIUM_DIR ${PROJECT_BINARY_DIR}/cesium)
if(Python3_Interpreter_FOUND AND FORMFLIGHT_NODE AND EXISTS ${FORMFLIGHT_CESIUM_DIR}/node_modules/cesium)
  add_test(NAME interop_czml_cesium COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/interop/interchange_interop.py
           --formflight $<TARGET_FILE:formflight> czml --node ${FORMFLIGHT_NODE} --cesium ${FORMFLIGHT_CESIUM_DIR})
  set_tests_properties(interop_czml_cesium PROPERTIES LABELS interop TIMEOUT 300)
elseif(FORMFLIGHT_REQUIRE_E2E)
  message(FATAL_ERROR "FORMFLIGHT_REQUIRE_E2E: node or ${FORMFLIGHT_CESIUM_DIR}/node_modules/cesium not found (tools/setup.sh --tests installs them)")
endif()

# The style check (label "lint"; package clang-format): every C++ file as .clang-format says.
find_program(FORMFLIGHT_CLANG_FORMAT clang-format)
if(FORMFLIGHT_CLANG_FORMAT)
  add_test(NAME format_check COMMAND bash ${PROJECT_SOURCE_DIR}/tools/check_format.sh ${FORMFLIGHT_CLANG_FORMAT})
  set_tests_properties(format_check PROPERTIES LABELS lint TIMEOUT 120)
elseif(FORMFLIGHT_REQUIRE_E2E)
  message(FATAL_ERROR "FORMFLIGHT_REQUIRE_E2E: clang-format not found (tools/setup.sh --tests installs it)")
endif()

# The layering check (label "lint"): every file of sim/, render/ and app/ includes only headers of
# its own layer and of the layers its library declares (BUILD/layers.txt, from CMake). Its twins run
# it over tests/data/layering_violations/, a small tree with one violation of each kind, and must
# find all of them (a check that cannot fail would pass them).
if(Python3_Interpreter_FOUND)
  add_test(NAME layering_check COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check_layering.py
           --layers ${PROJECT_BINARY_DIR}/layers.txt --root ${PROJECT_SOURCE_DIR})
  set(violations ${CMAKE_CURRENT_SOURCE_DIR}/data/layering_violations)
  add_test(NAME layering_check_finds_violations COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check_layering.py
           --layers ${violations}/layers.txt --root ${violations})
  add_test(NAME layering_check_finds_cycle COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check_layering.py
           --layers ${violations}/layers_cycle.txt --root ${violations})
  set_tests_properties(layering_check layering_check_finds_violations layering_check_finds_cycle PROPERTIES LABELS lint TIMEOUT 60)
  set_tests_properties(layering_check_finds_violations PROPERTIES PASS_REGULAR_EXPRESSION
    "app/io/file.cpp:2:10: layer io includes .*app/scenario/reader.hpp:4:10: layer scenario includes .*app/stray/stray.hpp:1:1: belongs to no declared layer.*sim/orbit.hpp:3:10: layer sim includes .*check_layering: 4 layering violations")
  set_tests_properties(layering_check_finds_cycle PROPERTIES PASS_REGULAR_EXPRESSION "the layers have a cycle: (render -> sim -> render|sim -> render -> sim)")
endif()
