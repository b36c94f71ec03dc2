# app/sweep/: campaigns (`formflight sweep`): sweep files, plans, engines, results and maps.
# Uses the scenario reader, the run statistics, the plotting and the output files of the app.
file(GLOB FORMFLIGHT_SWEEP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(formflight_sweep STATIC ${FORMFLIGHT_SWEEP_SOURCES})
target_link_libraries(formflight_sweep PUBLIC formflight_app_core)
