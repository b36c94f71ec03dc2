# Fuzz targets (docs/RELIABILITY.md, "Fuzzing"). Every fuzz/targets/NAME.cpp is one target, with
# its seed corpus (fuzz/corpus/NAME/, plus the folders in FUZZ_SEEDS_NAME below) and its dictionary
# fuzz/dictionaries/NAME.dict. Adding a target is adding that one file (and its seeds).
#  * Always: test_fuzz_regressions (default label) runs every target on fuzz/regressions/NAME/
#    (crashers found earlier, kept) and on its seeds.
#  * With -DFORMFLIGHT_FUZZ=ON (clang++; the whole build is instrumented with ASan + UBSan): the
#    libFuzzer executable fuzz_NAME, and the ctest fuzz_NAME_short (label "fuzz") that fuzzes for
#    FORMFLIGHT_FUZZ_SECONDS from the seeds, writing new corpus entries into the build folder.
set(FORMFLIGHT_FUZZ_SECONDS 25 CACHE STRING "Length of each short fuzz run (ctest -L fuzz), seconds")
set(FUZZ_SEEDS_scenario ${PROJECT_SOURCE_DIR}/assets/scenarios)
set(FUZZ_SEEDS_gfc ${PROJECT_SOURCE_DIR}/assets/gravity)
set(FUZZ_SEEDS_replay ${PROJECT_SOURCE_DIR}/assets/replays)
set(FUZZ_SEEDS_oem ${PROJECT_SOURCE_DIR}/tests/interop/oem_examples)
set(FUZZ_MAX_LEN_scenario 4096)
set(FUZZ_MAX_LEN_gfc 4096)
set(FUZZ_MAX_LEN_replay 4096)
set(FUZZ_MAX_LEN_oem 8192)

find_package(GTest REQUIRED)
file(GLOB fuzz_targets CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/targets/*.cpp)

add_library(formflight_fuzz_deps INTERFACE)
target_include_directories(formflight_fuzz_deps INTERFACE ${PROJECT_SOURCE_DIR})
target_compile_definitions(formflight_fuzz_deps INTERFACE FORMFLIGHT_ASSET_DIR="${FORMFLIGHT_ASSET_DIR}")
target_link_libraries(formflight_fuzz_deps INTERFACE PkgConfig::ERFA)
# Each target links the formflight libraries whose headers it includes (as the tests do).
set(regression_libraries "")

set(regression_args "")
foreach(source IN LISTS fuzz_targets)
  get_filename_component(name ${source} NAME_WE)
  # The folders that exist (libFuzzer stops at a missing one): own corpus, shared seeds, regressions.
  set(seeds "")
  foreach(folder IN ITEMS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name} ${FUZZ_SEEDS_${name}} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    if(IS_DIRECTORY ${folder})
      list(APPEND seeds ${folder})
      list(APPEND regression_args "${name}=${folder}")
    endif()
  endforeach()
  formflight_test_libraries(${source} libraries_${name})
  list(APPEND regression_libraries ${libraries_${name}})
  if(FORMFLIGHT_FUZZ)
    add_executable(fuzz_${name} ${source})
    target_compile_definitions(fuzz_${name} PRIVATE FORMFLIGHT_LIBFUZZER)
    target_link_libraries(fuzz_${name} PRIVATE formflight_fuzz_deps ${libraries_${name}})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    set(work ${CMAKE_CURRENT_BINARY_DIR}/corpus-${name})
    file(MAKE_DIRECTORY ${work} ${CMAKE_CURRENT_BINARY_DIR}/artifacts-${name})
    set(max_len 4096)
    if(DEFINED FUZZ_MAX_LEN_${name})
      set(max_len ${FUZZ_MAX_LEN_${name}})
    endif()
    add_test(NAME fuzz_${name}_short
             COMMAND fuzz_${name} -max_total_time=${FORMFLIGHT_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048
                     -max_len=${max_len} -print_final_stats=1
                     -dict=${CMAKE_CURRENT_SOURCE_DIR}/dictionaries/${name}.dict
                     -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/artifacts-${name}/
                     ${work} ${seeds})
    set_tests_properties(fuzz_${name}_short PROPERTIES LABELS fuzz TIMEOUT 600)
  endif()
endforeach()

add_executable(test_fuzz_regressions regressions_test.cpp ${fuzz_targets})
list(REMOVE_DUPLICATES regression_libraries)
target_link_libraries(test_fuzz_regressions PRIVATE formflight_fuzz_deps ${regression_libraries} GTest::gtest)
add_test(NAME test_fuzz_regressions COMMAND test_fuzz_regressions ${regression_args})
set_tests_properties(test_fuzz_regressions PROPERTIES LABELS fast TIMEOUT 300)
