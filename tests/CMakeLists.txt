find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per part; one test file per core file (tests/core/<name>_test.cpp).
# Tests that take long carry the ctest label "slow"; the stability suite "stability".
function(sievelab_add_test_dir name dir)
  file(GLOB sources CONFIGURE_DEPENDS ${dir}/*_test.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  sievelab_test_defaults(${name})
  # runs of the executable a test starts keep their settled beds in the build tree, not in the
  # user's cache (app/cache/bed_cache.hpp)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600
                       ENVIRONMENT "SIEVELAB_BED_CACHE=${PROJECT_BINARY_DIR}/test-bed-cache")
endfunction()

sievelab_add_test_dir(core_tests ${CMAKE_CURRENT_SOURCE_DIR}/core sievelab_core)
# What the ThreadSanitizer stage of .ci/run checks (the thread pool, the step on 1 and 2
# threads) in an executable of its own: a TSan build then compiles two test files, not all of
# core_tests. Not in `all` and not registered with ctest: core_tests runs the same tests.
add_executable(core_thread_tests EXCLUDE_FROM_ALL core/simulation_test.cpp core/thread_pool_test.cpp)
target_link_libraries(core_thread_tests PRIVATE sievelab_core GTest::gtest GTest::gtest_main)
sievelab_test_defaults(core_thread_tests)
# The step's pinned hashes alone (tests/core/step_test.cpp), for the core-only stage of .ci/run:
# there they run in a build without the CPU clones and without sanitizers, which checks the
# portable code's bits in seconds rather than the minutes they take under ASan.
add_executable(core_hash_tests EXCLUDE_FROM_ALL core/step_test.cpp)
target_link_libraries(core_hash_tests PRIVATE sievelab_core GTest::gtest GTest::gtest_main)
sievelab_test_defaults(core_hash_tests)
if(TARGET sievelab_render)
  sievelab_add_test_dir(render_tests ${CMAKE_CURRENT_SOURCE_DIR}/render sievelab_render sievelab_core)
endif()
if(TARGET sievelab_app_lib)
  sievelab_add_test_dir(app_tests ${CMAKE_CURRENT_SOURCE_DIR}/app sievelab_app_lib)
  if(TARGET sievelab_app_lib AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/app/CMakeLists.txt)
    add_subdirectory(app)
  endif()
endif()
if(TARGET sievelab-gui AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/gui/CMakeLists.txt)
  add_subdirectory(gui)
endif()
if(SIEVELAB_SANITIZE MATCHES "address")
  add_subdirectory(sanitizer)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/stability/CMakeLists.txt)
  add_subdirectory(stability)  # ctest label "stability"
endif()
