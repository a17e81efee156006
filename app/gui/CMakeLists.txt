# sievelab-gui: the window (GLFW + Debian's Dear ImGui 1.86 + the shared OpenGL renderer).
#
# The simulation side of the window (triple buffer, command queue, simulation loop and thread)
# is a library without GL so that tests/gui, and a ThreadSanitizer build of them, link it
# without a display.
add_library(sievelab_gui_sim STATIC sim_loop.cpp sim_thread.cpp)
target_link_libraries(sievelab_gui_sim PUBLIC sievelab_app_lib Threads::Threads)
sievelab_target_defaults(sievelab_gui_sim)

# The window's layout, its mouse camera (over the renderer's camera presets), its run history
# (the curves of the plots), the replay ring, numbered files and the recent-files list: no
# GLFW, no ImGui, so that tests/gui can check them.
if(TARGET sievelab_render)
  add_library(sievelab_gui_view STATIC window_layout.cpp orbit_camera.cpp run_history.cpp snapshot_ring.cpp
                                        numbered_file.cpp recent_files.cpp gui_keys.cpp shown_dump.cpp)
  target_link_libraries(sievelab_gui_view PUBLIC sievelab_gui_sim sievelab_render)
  sievelab_target_defaults(sievelab_gui_view)
endif()

find_package(PkgConfig)
if(PkgConfig_FOUND)
  pkg_check_modules(GLFW3 IMPORTED_TARGET glfw3)
endif()
find_path(SIEVELAB_IMGUI_INCLUDE_DIR imgui.h PATH_SUFFIXES imgui)
find_library(SIEVELAB_IMGUI_LIBRARY imgui)
find_library(SIEVELAB_STB_LIBRARY stb)  # Debian's libimgui leaves stb_truetype to libstb
# Debian ships the backends as sources; they are compiled into the window with our ImGui headers.
find_path(SIEVELAB_IMGUI_BACKENDS_DIR imgui_impl_glfw.cpp
          PATHS /usr/share/doc/libimgui-dev/examples/backends ${SIEVELAB_IMGUI_INCLUDE_DIR}/backends
          NO_DEFAULT_PATH)
if(NOT (GLFW3_FOUND AND SIEVELAB_IMGUI_INCLUDE_DIR AND SIEVELAB_IMGUI_LIBRARY AND SIEVELAB_STB_LIBRARY
        AND SIEVELAB_IMGUI_BACKENDS_DIR AND TARGET sievelab_render))
  message(STATUS "sievelab: GLFW, ImGui (libimgui-dev with its backend sources) or the renderer missing - "
                 "no sievelab-gui")
  return()
endif()

set(backend_sources ${SIEVELAB_IMGUI_BACKENDS_DIR}/imgui_impl_glfw.cpp ${SIEVELAB_IMGUI_BACKENDS_DIR}/imgui_impl_opengl3.cpp)
# Third-party code: not held to our warning flags. The OpenGL3 backend keeps its own small
# loader (imgui_impl_opengl3_loader.h, GL 3.x core via the GLX/EGL proc address); the renderer
# loads its entry points through glfwGetProcAddress (render/gl_api.hpp).
set_source_files_properties(${backend_sources} PROPERTIES COMPILE_OPTIONS "-w" SKIP_PRECOMPILE_HEADERS ON)

add_executable(sievelab-gui
  main.cpp
  bed_view.cpp
  gui_options.cpp
  gui_app.cpp
  gui_input.cpp
  gui_script.cpp
  overlays.cpp
  panels.cpp
  plot_draw.cpp
  plot_panels.cpp
  window_recorder.cpp
  view_framebuffer.cpp
  ${backend_sources})
target_include_directories(sievelab-gui SYSTEM PRIVATE ${SIEVELAB_IMGUI_INCLUDE_DIR} ${SIEVELAB_IMGUI_INCLUDE_DIR}/backends
                           ${SIEVELAB_CLI11_INCLUDE_DIR})
target_link_libraries(sievelab-gui PRIVATE sievelab_gui_sim sievelab_gui_view PkgConfig::GLFW3
                      ${SIEVELAB_IMGUI_LIBRARY} ${SIEVELAB_STB_LIBRARY} ${CMAKE_DL_LIBS})
sievelab_target_defaults(sievelab-gui)

include(GNUInstallDirs)
install(TARGETS sievelab-gui RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
