# Benchmarks (Google Benchmark): built with the project (FORMFLIGHT_BENCHMARKS), run by hand.
# Results and how to read them: docs/PERFORMANCE.md.
find_package(benchmark REQUIRED)
pkg_check_modules(GEOGRAPHICLIB_BENCH REQUIRED IMPORTED_TARGET geographiclib)

file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(source IN LISTS bench_sources)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE formflight_sim benchmark::benchmark PkgConfig::GEOGRAPHICLIB_BENCH)
  target_compile_definitions(${name} PRIVATE FORMFLIGHT_ASSET_DIR="${FORMFLIGHT_ASSET_DIR}")
endforeach()

# The peer of `formflight bench propagate`: Boost.odeint + GeographicLib + ERFA, plain user code.
find_package(Boost REQUIRED)
add_executable(odeint_peer ${CMAKE_CURRENT_SOURCE_DIR}/peers/odeint_peer.cpp)
target_link_libraries(odeint_peer PRIVATE Boost::headers PkgConfig::GEOGRAPHICLIB_BENCH PkgConfig::ERFA)
# odeint's steppers copy their (unused, uninitialised) scratch arrays when constructed: GCC's
# -Wmaybe-uninitialized fires inside Boost for that, nothing of ours.
target_compile_options(odeint_peer PRIVATE -Wno-maybe-uninitialized)
