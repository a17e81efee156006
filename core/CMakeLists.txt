# core: the physics. Links the standard library and Eigen only.
file(GLOB_RECURSE SIEVELAB_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sievelab_core STATIC ${SIEVELAB_CORE_SOURCES})
target_include_directories(sievelab_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sievelab_core PUBLIC Eigen3::Eigen Threads::Threads)
