# Process-level tests of the `sievelab` executable: exit statuses, outputs, refusal to
# overwrite, Ctrl-C. Each case of cli_test.sh is one ctest test.
if(TARGET sievelab)
  set(cases usage check presets run_outputs no_overwrite stability_stop core_scene_error interrupt frames_flags
      installed_layout resume sweep_grid sweep_emit_jobs sweep_bad_input sweep_interrupt report_sweep bed_cache
      export_injection folder_lock force_keeps_user_files symlink_temporaries full_disk sighup resume_checks_csv
      reproduce_bad_input reproduce_resume reproduce_interrupt)
  foreach(case IN LISTS cases)
    add_test(NAME cli.${case}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh ${case} $<TARGET_FILE:sievelab>
                     ${CMAKE_CURRENT_SOURCE_DIR}/scenes ${CMAKE_CURRENT_BINARY_DIR}/cli_${case}
                     $<IF:$<TARGET_EXISTS:sievelab_render>,render,norender> ${PROJECT_BINARY_DIR})
    set_tests_properties(cli.${case} PROPERTIES TIMEOUT 300)
  endforeach()
endif()

# The soak test: random SIGKILLs and SIGTERMs during a checkpointing run, each resumed, ending
# bit-identical to the run that never stopped (about a minute; label "slow": the Release stage
# runs it, the sanitizer stages do not).
if(TARGET sievelab)
  add_test(NAME soak.kill_and_resume
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/soak_test.sh $<TARGET_FILE:sievelab>
                   ${CMAKE_CURRENT_SOURCE_DIR}/scenes ${CMAKE_CURRENT_BINARY_DIR}/soak 45)
  set_tests_properties(soak.kill_and_resume PROPERTIES LABELS "slow;soak" TIMEOUT 300)
endif()

# A bounded run of the scene parser's fuzz target (-DSIEVELAB_BUILD_FUZZ=ON, clang): no crash,
# no hang, no accepted scene that fails to round-trip. New inputs go to the build tree's
# corpus; the presets and the test scenes seed it. Label "fuzz".
if(TARGET scene_parser_fuzz)
  set(SIEVELAB_FUZZ_SECONDS 60 CACHE STRING "seconds of the bounded fuzz run under ctest")
  # CI fixes the seed and the number of inputs (-DSIEVELAB_FUZZ_SEED=1 -DSIEVELAB_FUZZ_RUNS=N) so
  # that a run that passed here passes there; seed 0 and runs -1: random, bounded by time only.
  set(SIEVELAB_FUZZ_SEED 0 CACHE STRING "libFuzzer -seed (0: random)")
  set(SIEVELAB_FUZZ_RUNS -1 CACHE STRING "libFuzzer -runs (-1: unbounded, time only)")
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/fuzz_corpus)
  add_test(NAME fuzz.scene_parser
           COMMAND scene_parser_fuzz -max_total_time=${SIEVELAB_FUZZ_SECONDS} -seed=${SIEVELAB_FUZZ_SEED}
                   -runs=${SIEVELAB_FUZZ_RUNS} -timeout=10 -rss_limit_mb=2048
                   ${CMAKE_CURRENT_BINARY_DIR}/fuzz_corpus ${PROJECT_SOURCE_DIR}/assets/scenes
                   ${CMAKE_CURRENT_SOURCE_DIR}/scenes ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_seeds)
  set_tests_properties(fuzz.scene_parser PROPERTIES LABELS fuzz TIMEOUT 600)
endif()

# The LIGGGHTS exporter over arbitrary scene names and folder paths (same bounds, label "fuzz"):
# no deck line, data-file line or shell word that the exporter did not write.
if(TARGET liggghts_export_fuzz)
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/fuzz_corpus_export)
  add_test(NAME fuzz.liggghts_export
           COMMAND liggghts_export_fuzz -max_total_time=${SIEVELAB_FUZZ_SECONDS} -seed=${SIEVELAB_FUZZ_SEED}
                   -runs=${SIEVELAB_FUZZ_RUNS} -timeout=10 -rss_limit_mb=2048
                   ${CMAKE_CURRENT_BINARY_DIR}/fuzz_corpus_export ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_seeds_export)
  set_tests_properties(fuzz.liggghts_export PROPERTIES LABELS fuzz TIMEOUT 600)
endif()

# The VTK dumps are read back by libxml2 when it is installed (libxml2-dev); the tests that
# need it are left out of the build otherwise.
find_package(LibXml2 QUIET)
if(LibXml2_FOUND AND TARGET app_tests)
  target_link_libraries(app_tests PRIVATE LibXml2::LibXml2)
  target_compile_definitions(app_tests PRIVATE SIEVELAB_HAVE_LIBXML2)
endif()

# The --vtk dumps read back by an independent VTK XML reader (meshio, Debian python3-meshio);
# skipped (exit 77) where it is not installed.
if(TARGET sievelab AND EXISTS /usr/bin/python3)
  add_test(NAME cli.vtk_meshio
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/vtk_meshio_check.py $<TARGET_FILE:sievelab>
                   ${CMAKE_CURRENT_SOURCE_DIR}/scenes/tiny_sieve.toml ${CMAKE_CURRENT_BINARY_DIR}/cli_vtk_meshio)
  set_tests_properties(cli.vtk_meshio PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()

# Pre-flight tests and settling through the `sievelab` executable (cli_preflight_test.sh).
if(TARGET sievelab)
  foreach(case IN ITEMS check_like_run plane_line zero_particles no_gravity settle_interrupt memory)
    add_test(NAME cli_preflight.${case}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_preflight_test.sh ${case} $<TARGET_FILE:sievelab>
                     ${CMAKE_CURRENT_SOURCE_DIR}/scenes ${CMAKE_CURRENT_BINARY_DIR}/cli_preflight_${case})
    set_tests_properties(cli_preflight.${case} PROPERTIES TIMEOUT 300)
  endforeach()
endif()
