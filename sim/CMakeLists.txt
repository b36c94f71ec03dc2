# formflight_sim: the pure simulation library. Eigen and ERFA only: no GL, ImGui,
# FFmpeg, threads or files other than the gravity-field reader.
file(GLOB_RECURSE FORMFLIGHT_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(formflight_sim STATIC ${FORMFLIGHT_SIM_SOURCES})
target_include_directories(formflight_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(formflight_sim PUBLIC Eigen3::Eigen PRIVATE PkgConfig::ERFA)

# The SIMD kernels are compiled for processors with fused multiply-add (AVX-512F has it). GCC 12's
# SLP vectorizer turns pairs like (a*b + c*d, a*d - c*b) into vfmaddsub/vfmsubadd even under
# -ffp-contract=off, which gave the AVX-512 pair kernel other bits than the scalar path (the
# EpsilonSweepGravity replay diverged on AVX-512 machines). The kernels are written with explicit
# vectors, so they lose nothing without it. test_sim_objects checks that no sim object holds
# a fused multiply-add instruction.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  file(GLOB_RECURSE FORMFLIGHT_SIM_SIMD_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_avx2.cpp
       ${CMAKE_CURRENT_SOURCE_DIR}/*_avx512.cpp)
  set_source_files_properties(${FORMFLIGHT_SIM_SIMD_SOURCES} PROPERTIES COMPILE_OPTIONS -fno-tree-slp-vectorize)
endif()
formflight_declare_layer(sim sim)
