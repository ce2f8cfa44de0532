# verification/plot/: figures rendered off-screen (issue 4, "Reports"). Geometry goes
# through a Renderer back end, OSMesa or EGL surfaceless; whichever is missing at configure
# time is left out, and a build with neither is refused. Text is FreeType, files libpng.
find_package(PkgConfig REQUIRED)
find_package(Freetype REQUIRED)
find_package(PNG REQUIRED)
pkg_check_modules(MPO_OSMESA IMPORTED_TARGET osmesa)
pkg_check_modules(MPO_EGL IMPORTED_TARGET egl)
pkg_check_modules(MPO_OPENGL IMPORTED_TARGET opengl)
if(NOT MPO_OPENGL_FOUND)
  pkg_check_modules(MPO_OPENGL IMPORTED_TARGET gl)
endif()
if(NOT MPO_OSMESA_FOUND AND NOT (MPO_EGL_FOUND AND MPO_OPENGL_FOUND))
  message(FATAL_ERROR "verification/plot needs an off-screen OpenGL: neither OSMesa "
    "(pkg-config osmesa; Debian libosmesa6-dev) nor EGL with OpenGL (pkg-config egl and "
    "opengl or gl; Debian libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri) was found")
endif()

add_library(mpo_plot STATIC renderer.cpp gl_draw.cpp triangles.cpp clip.cpp ticks.cpp text.cpp
  png_writer.cpp chart_layout.cpp chart_drawing.cpp render_chart.cpp render_bars.cpp)
target_compile_options(mpo_plot PRIVATE ${MPO_HOST_WARNINGS})
target_include_directories(mpo_plot PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(mpo_plot PRIVATE Freetype::Freetype PNG::PNG)
target_compile_definitions(mpo_plot PRIVATE
  MPO_PLOT_FONT="/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf")
# Both libraries export every gl* entry point; the back ends call GL only through pointers
# from their own GetProcAddress, so the two can share a process without clashing.
if(MPO_OSMESA_FOUND)
  target_sources(mpo_plot PRIVATE renderer_osmesa.cpp)
  target_compile_definitions(mpo_plot PUBLIC MPO_PLOT_HAVE_OSMESA=1)
  target_link_libraries(mpo_plot PRIVATE PkgConfig::MPO_OSMESA)
endif()
if(MPO_EGL_FOUND AND MPO_OPENGL_FOUND)
  target_sources(mpo_plot PRIVATE renderer_egl.cpp)
  target_compile_definitions(mpo_plot PUBLIC MPO_PLOT_HAVE_EGL=1)
  target_link_libraries(mpo_plot PRIVATE PkgConfig::MPO_EGL PkgConfig::MPO_OPENGL)
endif()
# The GL headers only (types and constants) for the shared drawing code.
if(MPO_OPENGL_FOUND)
  target_include_directories(mpo_plot PRIVATE ${MPO_OPENGL_INCLUDE_DIRS})
endif()

add_executable(plot_tests tests/plot_test.cpp tests/plot_test_support.cpp)
target_compile_options(plot_tests PRIVATE ${MPO_HOST_WARNINGS})
target_link_libraries(plot_tests PRIVATE mpo_plot mpo_test_support PNG::PNG GTest::gtest_main)
gtest_discover_tests(plot_tests DISCOVERY_TIMEOUT 60)
