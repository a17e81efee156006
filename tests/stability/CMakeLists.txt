# The stability suite (ctest label "stability"): extreme scenes either run stably - no NaN,
# energy bounded by what the mesh put in, nothing through the mesh or the wall or out of the
# domain - or are refused before their first step with a message naming the cause and a
# setting that works. Short runs on small beds: the whole suite takes < 3 min in Release on 2 cores.
add_executable(stability_tests stability_case.cpp material_test.cpp drive_test.cpp bed_test.cpp)
target_link_libraries(stability_tests PRIVATE sievelab_core GTest::gtest GTest::gtest_main)
sievelab_test_defaults(stability_tests)
gtest_discover_tests(stability_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS stability TIMEOUT 600)
