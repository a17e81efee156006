# Process-level tests of the `sievelab` executable: exit statuses, outputs, refusal to
# overwrite, Ctrl-C. Each case of cli_test.sh is one ctest test.
if(NOT TARGET sievelab)
  return()
endif()
set(cases usage check presets run_outputs no_overwrite stability_stop core_scene_error interrupt frames_flags)
foreach(case IN LISTS cases)
  add_test(NAME cli.${case}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh ${case} $<TARGET_FILE:sievelab>
                   ${CMAKE_CURRENT_SOURCE_DIR}/scenes ${CMAKE_CURRENT_BINARY_DIR}/cli_${case}
                   $<IF:$<TARGET_EXISTS:sievelab_render>,render,norender>)
  set_tests_properties(cli.${case} PROPERTIES TIMEOUT 300)
endforeach()
