# render: the off-screen renderer (snapshots and plots to images), OpenGL 3.3 core through an
# OSMesa or EGL surfaceless context. Added by the top-level file when one of them and stb exist.
set(SIEVELAB_RENDER_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/aperture_marks.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/camera.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/colour_map.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/egl_context.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/embedded_font.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/font_atlas.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/frame_annotation.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/frame_writer.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/gl_api.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/gl_context.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/gpu_mesh.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/image.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/offscreen_target.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/osmesa_context.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/particle_filter.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/plot_layout.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/plot_presets.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/plot_renderer.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/shader_program.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/shader_sources.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/shared_library.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/sieve_model.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/snapshot_renderer.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/sphere_batch.cpp
)
file(GLOB SIEVELAB_SHADER_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.glsl
     ${PROJECT_SOURCE_DIR}/shaders/*.vert ${PROJECT_SOURCE_DIR}/shaders/*.frag)

# The shaders become string literals in the binary, so that it runs from any folder.
set(SIEVELAB_EMBEDDED_SHADERS ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_shaders.cpp)
add_custom_command(
  OUTPUT ${SIEVELAB_EMBEDDED_SHADERS}
  COMMAND ${CMAKE_COMMAND} -DSHADER_DIR=${PROJECT_SOURCE_DIR}/shaders -DOUTPUT=${SIEVELAB_EMBEDDED_SHADERS}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  DEPENDS ${SIEVELAB_SHADER_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  COMMENT "Embedding shaders/ into the renderer")

add_library(sievelab_render STATIC ${SIEVELAB_RENDER_SOURCES} ${SIEVELAB_EMBEDDED_SHADERS})
target_link_libraries(sievelab_render PUBLIC sievelab_core)
sievelab_target_defaults(sievelab_render)
target_include_directories(sievelab_render PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(sievelab_render SYSTEM PRIVATE ${STB_INCLUDE_DIR})
# OSMesa and EGL are opened with dlopen when the first context is made
# (render/shared_library.hpp): only their headers are needed at build time.
if(OSMESA_FOUND)
  target_include_directories(sievelab_render SYSTEM PRIVATE ${OSMESA_INCLUDE_DIRS})
  target_compile_definitions(sievelab_render PRIVATE SIEVELAB_HAVE_OSMESA=1)
endif()
if(EGL_FOUND)
  target_include_directories(sievelab_render SYSTEM PRIVATE ${EGL_INCLUDE_DIRS})
  target_compile_definitions(sievelab_render PRIVATE SIEVELAB_HAVE_EGL=1)
endif()
target_link_libraries(sievelab_render PRIVATE ${CMAKE_DL_LIBS})

# zlib, when present, compresses the PNGs three times faster than stb's own deflate.
find_package(ZLIB)
if(ZLIB_FOUND)
  target_link_libraries(sievelab_render PRIVATE ZLIB::ZLIB)
  target_compile_definitions(sievelab_render PRIVATE SIEVELAB_HAVE_ZLIB=1)
endif()

# The plot font (DejaVu Sans) is embedded at build time too (.incbin), so that plots have
# text wherever the binary runs.
find_file(SIEVELAB_FONT_FILE DejaVuSans.ttf
          PATHS ${PROJECT_SOURCE_DIR}/assets/fonts /usr/share/fonts/truetype/dejavu /usr/share/fonts/TTF
                /usr/share/fonts/dejavu /usr/local/share/fonts
          NO_DEFAULT_PATH)
if(SIEVELAB_FONT_FILE)
  target_compile_definitions(sievelab_render PRIVATE SIEVELAB_FONT_FILE="${SIEVELAB_FONT_FILE}")
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/embedded_font.cpp PROPERTIES OBJECT_DEPENDS ${SIEVELAB_FONT_FILE})
else()
  message(WARNING "sievelab: DejaVuSans.ttf not found - plots will have no text (install fonts-dejavu-core)")
endif()
