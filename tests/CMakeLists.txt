# Every tests/test_*.cpp is one GoogleTest executable in the default (fast) suite;
# every tests/long/test_*.cpp is in the "long" label, which CI does not run by default
# (run it with: ctest --test-dir build -L long).
find_package(GTest REQUIRED)
pkg_check_modules(GEOGRAPHICLIB REQUIRED IMPORTED_TARGET geographiclib)

add_library(formflight_test_support INTERFACE)
target_compile_definitions(formflight_test_support INTERFACE
  FORMFLIGHT_ASSET_DIR="${FORMFLIGHT_ASSET_DIR}"
  FORMFLIGHT_BINARY="$<TARGET_FILE:formflight>")
target_link_libraries(formflight_test_support INTERFACE
  formflight_sim formflight_render formflight_app_core GTest::gtest GTest::gtest_main PkgConfig::GEOGRAPHICLIB PkgConfig::ERFA)

function(formflight_add_tests glob label timeout)
  file(GLOB sources CONFIGURE_DEPENDS ${glob})
  foreach(source IN LISTS sources)
    get_filename_component(name ${source} NAME_WE)
    if(label STREQUAL "long")
      set(name "long_${name}")
    endif()
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE formflight_test_support)
    add_dependencies(${name} formflight)
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES LABELS ${label} TIMEOUT ${timeout})
  endforeach()
endfunction()

formflight_add_tests(${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp fast 300)
formflight_add_tests(${CMAKE_CURRENT_SOURCE_DIR}/long/test_*.cpp long 7200)
# test_sim_objects reads the built library with nm and objdump: label "objects" as well, which the
# sanitized pass (tools/ci_reliability.sh) skips, as its archive is another compiler's.
set_tests_properties(test_sim_objects PROPERTIES LABELS "fast;objects")
target_compile_definitions(test_sim_objects PRIVATE FORMFLIGHT_SIM_LIBRARY="$<TARGET_FILE:formflight_sim>")

# Designed to fail: the hostile-client suite's slow-client check against a server whose request
# deadline the test's own build raises to a minute (FORMFLIGHT_HOSTILE_RAISED_LIMIT).
add_executable(test_live_hostile_raised ${CMAKE_CURRENT_SOURCE_DIR}/test_live_hostile.cpp)
target_link_libraries(test_live_hostile_raised PRIVATE formflight_test_support)
target_compile_definitions(test_live_hostile_raised PRIVATE FORMFLIGHT_HOSTILE_RAISED_LIMIT)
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

# Campaigns (app/sweep/): tests/sweep/test_*.cpp link the sweep library. The Slurm and GNU
# parallel tests start external programs (a real single-node cluster): label "cluster".
file(GLOB FORMFLIGHT_SWEEP_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sweep/test_*.cpp)
foreach(source IN LISTS FORMFLIGHT_SWEEP_TESTS)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE formflight_test_support formflight_sweep)
  add_dependencies(${name} formflight)
  add_test(NAME ${name} COMMAND ${name})
  if(name MATCHES "cluster")
    set_tests_properties(${name} PROPERTIES LABELS cluster TIMEOUT 600
                         ENVIRONMENT "FORMFLIGHT_SLURM_CLUSTER_SCRIPT=${PROJECT_SOURCE_DIR}/tools/slurm_test_cluster.sh")
  else()
    set_tests_properties(${name} PROPERTIES LABELS fast TIMEOUT 300)
  endif()
endforeach()
