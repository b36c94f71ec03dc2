# formflight_render: the off-screen renderer (OSMesa or EGL, OpenGL 3.3 core). Of formflight_sim it
# uses plain data and small helpers only, never the propagation: Snapshot (sim/snapshot.hpp and the
# headers it includes), sim/units.hpp, Vec3 (sim/vec3.hpp), the Hill frame of the camera
# (sim/diagnostics/relative_motion.hpp), the overlay's date (sim/ephemeris/epoch.hpp) and
# ParameterChange (sim/parameter_change.hpp), which the overlay returns.
# GL entry points are loaded at run time from the context's backend (render/gl_api.hpp), so
# libGL is not linked: only its headers (GL/glcorearb.h, from libgl-dev) are used.
# Dear ImGui (Debian's libimgui-dev 1.86, with stb from libstb) draws the overlay; its OpenGL3
# backend is not used (render/imgui_gl_backend.hpp says why), so nothing of it needs libGL either.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
find_path(GLM_INCLUDE_DIR glm/glm.hpp REQUIRED)
find_path(STB_INCLUDE_DIR stb/stb_image.h REQUIRED)
find_path(GLCOREARB_INCLUDE_DIR GL/glcorearb.h REQUIRED)

file(GLOB FORMFLIGHT_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(formflight_render STATIC ${FORMFLIGHT_RENDER_SOURCES})
target_include_directories(formflight_render PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(formflight_render SYSTEM PUBLIC ${GLM_INCLUDE_DIR} ${GLCOREARB_INCLUDE_DIR}
                           PRIVATE ${STB_INCLUDE_DIR})
# The shader folder of this source tree: the default of default_render_assets(); an installed
# program passes its own folder in RenderAssets.
target_compile_definitions(formflight_render PRIVATE FORMFLIGHT_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders")
target_link_libraries(formflight_render PUBLIC formflight_sim PRIVATE PkgConfig::OSMESA PkgConfig::EGL PkgConfig::IMGUI)
formflight_declare_layer(render render sim)
