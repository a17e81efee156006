# app: the faces over the core. The `sievelab` command line is headless (no GLFW, no ImGui);
# the window (sievelab-gui) lives under app/gui and is added at the end of this file.

find_package(nlohmann_json 3 QUIET)
find_path(SIEVELAB_TOMLPP_INCLUDE_DIR toml++/toml.h)   # libtomlplusplus-dev (header-only use)
find_path(SIEVELAB_CLI11_INCLUDE_DIR CLI/CLI.hpp)      # libcli11-dev
if(NOT (nlohmann_json_FOUND AND SIEVELAB_TOMLPP_INCLUDE_DIR AND SIEVELAB_CLI11_INCLUDE_DIR))
  message(STATUS "sievelab: nlohmann-json, toml++ or CLI11 missing (scripts/install-deps.sh) - "
                 "building without the command line and the window")
  return()
endif()

# libFuzzer builds instrument the parser (this folder's code) for coverage; clang only.
if(SIEVELAB_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SIEVELAB_BUILD_FUZZ needs clang (CC=clang-16 CXX=clang++-16, from scripts/install-deps.sh --ci)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Everything of the command line but main(): scene files, the run loop, the output writers.
# Linked by tests/app (app_tests) and by the window, which loads and saves scenes too.
add_library(sievelab_app_lib STATIC
  # scene files: the schema of keys, the reader and writer, consistency, presets
  scene/scene_keys.cpp
  scene/toml_guard.cpp
  scene/entry_split.cpp
  scene/scene_reader.cpp
  scene/scene_file.cpp
  scene/scene_writer.cpp
  scene/scene_consistency.cpp
  scene/presets.cpp
  # outputs: CSV, summary.json, VTK, frames, progress, number formats
  outputs/atomic_write.cpp
  outputs/output_folder.cpp
  outputs/state_io.cpp
  outputs/number_format.cpp
  outputs/csv_outputs.cpp
  outputs/summary_json.cpp
  outputs/progress.cpp
  outputs/settle_progress.cpp
  outputs/frame_hook.cpp
  outputs/written_files.cpp
  outputs/vtk_geometry.cpp
  outputs/vtk_writer.cpp
  # the settled-bed cache
  cache/bed_cache.cpp
  # commands: run (and resume), check and the listings, converge
  commands/run_command.cpp
  commands/run_loop.cpp
  commands/run_resume.cpp
  commands/info_commands.cpp
  commands/preflight_report.cpp
  commands/converge_study.cpp
  commands/converge_plot.cpp
  commands/converge_command.cpp
  # sweep: grids of runs and their aggregate
  sweep/sweep_grid.cpp
  sweep/sweep_aggregate.cpp
  sweep/sweep_runner.cpp
  sweep/sweep_command.cpp
  # report: HTML over a sweep
  report/report_snapshot.cpp
  report/report_figures.cpp
  report/report_html.cpp
  report/report_labels.cpp
  report/report_command.cpp
  # reproduce: the paper's findings, judged over seeds
  reproduce/verdict.cpp
  reproduce/run_measures.cpp
  reproduce/findings.cpp
  reproduce/findings_eval.cpp
  reproduce/reproduce_command.cpp
  # export: the LIGGGHTS deck and STL meshes
  export/stl_mesh.cpp
  export/liggghts_deck.cpp)
target_include_directories(sievelab_app_lib PUBLIC ${PROJECT_SOURCE_DIR} ${SIEVELAB_TOMLPP_INCLUDE_DIR})
target_link_libraries(sievelab_app_lib PUBLIC sievelab_core PRIVATE nlohmann_json::nlohmann_json)
sievelab_target_defaults(sievelab_app_lib)
target_compile_definitions(sievelab_app_lib
  PUBLIC SIEVELAB_VERSION="${PROJECT_VERSION}"
  PRIVATE SIEVELAB_SCENES_DIR="${PROJECT_SOURCE_DIR}/assets/scenes")
# Frames and video (--frames, --video) are served by the off-screen renderer when it is built.
if(TARGET sievelab_render)
  target_compile_definitions(sievelab_app_lib PUBLIC SIEVELAB_HAVE_RENDER)
  target_link_libraries(sievelab_app_lib PUBLIC sievelab_render)
endif()

if(SIEVELAB_BUILD_APP)
  add_executable(sievelab main.cpp)
  target_include_directories(sievelab PRIVATE ${SIEVELAB_CLI11_INCLUDE_DIR})
  target_link_libraries(sievelab PRIVATE sievelab_app_lib)
  sievelab_target_defaults(sievelab)

  include(GNUInstallDirs)
  # component "cli": `cmake --install BUILD --component cli` installs the command line alone
  install(TARGETS sievelab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT cli)
  # presets.cpp looks for <exe>/../share/sievelab/scenes
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/assets/scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/sievelab/scenes
          COMPONENT cli FILES_MATCHING PATTERN "*.toml")
endif()

# The fuzz targets (tests/app/CMakeLists.txt runs each for a bounded time).
if(SIEVELAB_BUILD_FUZZ)
  add_executable(scene_parser_fuzz fuzz/scene_parser_fuzz.cpp)
  target_link_libraries(scene_parser_fuzz PRIVATE sievelab_app_lib)
  sievelab_target_defaults(scene_parser_fuzz)
  target_link_options(scene_parser_fuzz PRIVATE -fsanitize=fuzzer)
  # the LIGGGHTS exporter's user text: no deck line, data line or shell word that it did not write
  add_executable(liggghts_export_fuzz fuzz/liggghts_export_fuzz.cpp)
  target_link_libraries(liggghts_export_fuzz PRIVATE sievelab_app_lib)
  target_link_options(liggghts_export_fuzz PRIVATE -fsanitize=fuzzer)
endif()

# ---- GUI (sievelab-gui) ----------------------------------------------------------------------
# The window needs GLFW and ImGui; app/gui/CMakeLists.txt defines the target `sievelab-gui`
# (it may link sievelab_app_lib for loading and saving scenes).
if(SIEVELAB_BUILD_GUI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/gui/CMakeLists.txt)
  add_subdirectory(gui)
endif()
