# app/interchange/ (formflight_interchange): trajectory files for other tools: CCSDS OEM (write
# and read, with the interpolation the files name) and CZML for Cesium. It depends on sim (epochs,
# time scales, frames) and on render's header-only palette for the CZML colours; it writes no
# files itself (the commands write what it returns with app's atomic files).
file(GLOB FORMFLIGHT_INTERCHANGE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(formflight_interchange STATIC ${FORMFLIGHT_INTERCHANGE_SOURCES})
target_include_directories(formflight_interchange PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(formflight_interchange PUBLIC formflight_sim PRIVATE PkgConfig::ERFA)
