# Tests of the window (added by tests/CMakeLists.txt when the target sievelab-gui exists).
#   gui_tests           the hand-off pieces, the simulation loop, the mouse camera, the plots'
#                       history, the replay ring, numbered and recent files, the key table, the
#                       frames' spacing, one thread or the pool step by step
#   gui_handoff_stress  commands hammered while a real Simulation runs on its thread; label
#                       "tsan": the lead's CI runs it in a -DSIEVELAB_SANITIZE=thread build
#   gui_window          the real window under Xvfb in scripted mode, its screenshot checked;
#                       label "gui"
#   gui_options.non_finite  the window's number options refuse NaN and infinities (exit 2)
#   gui_window_features its keys (F1, Ctrl+S), a live change's mark, the layout at 1024x768
#                       and 1366x768, a dropped scene file; label "gui"
#   gui_window_replay   the replay bar scrubbed back to a snapshot shown earlier shows it bit for
#                       bit, and End returns to the live one; label "gui"
add_executable(gui_tests snapshot_exchange_test.cpp command_queue_test.cpp sim_loop_test.cpp orbit_camera_test.cpp
                         run_history_test.cpp snapshot_ring_test.cpp window_files_test.cpp gui_keys_test.cpp
                         frame_pacing_test.cpp thread_choice_test.cpp)
target_link_libraries(gui_tests PRIVATE sievelab_gui_sim sievelab_gui_view GTest::gtest GTest::gtest_main)
gtest_discover_tests(gui_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

add_executable(gui_handoff_stress handoff_stress_test.cpp)
target_link_libraries(gui_handoff_stress PRIVATE sievelab_gui_sim GTest::gtest GTest::gtest_main)
add_test(NAME gui_handoff_stress COMMAND gui_handoff_stress)
set_tests_properties(gui_handoff_stress PROPERTIES LABELS tsan TIMEOUT 600)

add_executable(gui_window_test window_screenshot_test.cpp window_features_test.cpp window_replay_test.cpp)
target_link_libraries(gui_window_test PRIVATE sievelab_gui_view GTest::gtest GTest::gtest_main)
target_compile_definitions(gui_window_test PRIVATE SIEVELAB_GUI_EXE="$<TARGET_FILE:sievelab-gui>"
                                                   SIEVELAB_TEST_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
add_test(NAME gui_window COMMAND gui_window_test --gtest_filter=GuiWindow.*)
add_test(NAME gui_options.non_finite COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gui_options_test.sh $<TARGET_FILE:sievelab-gui>)
add_test(NAME gui_window_features COMMAND gui_window_test --gtest_filter=GuiWindowKeys.*:GuiWindowLayout.*:GuiWindowDrop.*)
add_test(NAME gui_window_replay COMMAND gui_window_test --gtest_filter=GuiWindowReplay.*)
set_tests_properties(gui_window gui_window_features gui_window_replay PROPERTIES LABELS gui TIMEOUT 900
                     ENVIRONMENT "SIEVELAB_BED_CACHE=${CMAKE_CURRENT_BINARY_DIR}/gui_window_bed_cache")
sievelab_test_defaults(gui_tests gui_handoff_stress gui_window_test)
