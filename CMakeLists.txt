cmake_minimum_required(VERSION 3.25)
project(sievelab VERSION 0.1.0 LANGUAGES C CXX)

# ---- parts (each can be switched off; a headless build needs neither GLFW nor ImGui) ----
option(SIEVELAB_BUILD_APP    "sievelab command line" ON)
option(SIEVELAB_BUILD_RENDER "off-screen renderer (OSMesa/EGL): frames and plots" ON)
option(SIEVELAB_BUILD_GUI    "sievelab-gui window (GLFW + Dear ImGui)" ON)
option(SIEVELAB_BUILD_TESTS  "GoogleTest suites under ctest" ON)
option(SIEVELAB_BUILD_BENCH  "Google Benchmark executables and the peer bench" OFF)
option(SIEVELAB_BUILD_FUZZ   "libFuzzer target for the scene parser (clang only)" OFF)
option(SIEVELAB_BUILD_PYTHON "Python module (pybind11, NumPy), when they are found" ON)
set(SIEVELAB_SANITIZE "" CACHE STRING "sanitizers: '' | address,undefined | thread")
set(SIEVELAB_ARCH "" CACHE STRING "target CPU for -march ('' portable x86-64 | x86-64-v3 | native)")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

# What every sievelab target is built with, set per target (third-party code compiled into a
# target keeps its own flags, see app/gui/CMakeLists.txt):
#   -Wall -Wextra       warnings, kept clean in GCC and clang;
#   -ffp-contract=off   determinism: no fused multiply-add contraction, so results do not depend
#                       on what the compiler chose to fuse (Box2D does the same).
#   -fno-math-errno     no errno from sqrt and the like (nothing reads it): a square root is then
#                       one instruction, not a call on the NaN path, and a loop that takes roots
#                       can be vectorised. The values are the same:
#                       IEEE square roots are correctly rounded either way.
#   precompiled Eigen (SIEVELAB_PCH): every target's sources include it through the core's
#                       headers, and parsing it is most of a small file's compile time
#                       (sievelab_precompile_headers below).
option(SIEVELAB_PCH "precompile the headers every source parses (Eigen; GoogleTest in the tests)" ON)
function(sievelab_target_defaults)
  foreach(target IN LISTS ARGN)
    target_compile_options(${target} PRIVATE -Wall -Wextra -ffp-contract=off -fno-math-errno)
    set_property(GLOBAL APPEND PROPERTY SIEVELAB_PCH_TARGETS ${target})
  endforeach()
endfunction()
# The tests' targets: where the sources and the build are, and GoogleTest precompiled too (all
# with the same definitions, so that they can share one PCH).
function(sievelab_test_defaults)
  sievelab_target_defaults(${ARGN})
  foreach(target IN LISTS ARGN)
    target_compile_definitions(${target} PRIVATE SIEVELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                 SIEVELAB_BINARY_DIR="${PROJECT_BINARY_DIR}")
  endforeach()
  set_property(GLOBAL APPEND PROPERTY SIEVELAB_PCH_TEST_TARGETS ${ARGN})
endfunction()
# Run once every target exists (deferred to the end of this file): with GCC, one precompiled
# header per kind of target instead of one per target. GCC takes a PCH only where the flags
# that shape its code match (-fPIC among them), so the kinds are: position-independent or not,
# the Python module (hidden visibility) apart, test or not; the first target of a kind makes the
# PCH and the others reuse it (a release build makes 4 instead of 15: half a minute of CPU on
# two cores). clang refuses a PCH made with other flags outright, so there each target makes
# its own.
# Sets out_var when target links to wanted, directly or through the libraries it links.
function(sievelab_links_to target wanted out_var)
  set(found FALSE)
  set(queue ${target})
  set(seen "")
  while(queue AND NOT found)
    list(POP_FRONT queue t)
    if(t IN_LIST seen OR NOT TARGET ${t})
      continue()
    endif()
    list(APPEND seen ${t})
    get_target_property(links ${t} LINK_LIBRARIES)
    if(NOT links)
      set(links "")
    endif()
    if(wanted IN_LIST links)
      set(found TRUE)
    endif()
    list(APPEND queue ${links})
  endwhile()
  set(${out_var} ${found} PARENT_SCOPE)
endfunction()
function(sievelab_precompile_headers)
  if(NOT SIEVELAB_PCH)
    return()
  endif()
  get_property(targets GLOBAL PROPERTY SIEVELAB_PCH_TARGETS)
  get_property(tests GLOBAL PROPERTY SIEVELAB_PCH_TEST_TARGETS)
  set(common <Eigen/Core> <Eigen/Geometry> <vector> <string> <cmath>)
  foreach(target IN LISTS targets)
    get_target_property(type ${target} TYPE)
    get_target_property(pic ${target} POSITION_INDEPENDENT_CODE)
    if(type STREQUAL "MODULE_LIBRARY")
      set(kind module)
    elseif(pic)
      set(kind pic)
    else()
      set(kind plain)
    endif()
    set(headers ${common})
    if(target IN_LIST tests)
      string(APPEND kind _test)
      list(APPEND headers <gtest/gtest.h>)
    else()
      # GCC refuses a PCH made with a macro that the user does not define (the app's
      # SIEVELAB_VERSION): programs of the app and programs without it are kinds apart. (The
      # tests' owner, core_tests, defines only what every test defines.)
      sievelab_links_to(${target} sievelab_app_lib app)
      if(app)
        string(APPEND kind _app)
      endif()
    endif()
    # a target left out of `all` makes its own: reusing would make the owner's whole target
    # part of its build
    get_target_property(aside ${target} EXCLUDE_FROM_ALL)
    if(aside)
      target_precompile_headers(${target} PRIVATE ${headers})
    elseif(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND DEFINED pch_owner_${kind})
      target_precompile_headers(${target} REUSE_FROM ${pch_owner_${kind}})
    else()
      target_precompile_headers(${target} PRIVATE ${headers})
      set(pch_owner_${kind} ${target})
    endif()
  endforeach()
endfunction()
cmake_language(DEFER CALL sievelab_precompile_headers)
# Wider vectors for the whole build (-march). The results stay bit for bit those of the portable
# build: no contraction and no reassociation either way, and libm picks its code path at run
# time whatever the flags. Without it the hot loops still get them (SIEVELAB_CPU_CLONES below).
if(SIEVELAB_ARCH)
  add_compile_options(-march=${SIEVELAB_ARCH})
  add_compile_definitions(SIEVELAB_ARCH_NAME="${SIEVELAB_ARCH}")
endif()
# The same without -march: the hot loops of the step built for AVX-512, AVX2 and the baseline,
# one picked at load time by the CPU (core/util/cpu_clones.hpp). GCC on x86-64 only, and not
# in sanitizer builds, which check the portable code: under TSan the pick (an ifunc resolver,
# run while the program is being relocated, before TSan's runtime is up) crashes, and under
# ASan three instrumented, flattened copies of the step took 6 minutes to compile.
option(SIEVELAB_CPU_CLONES "hot loops also built for x86-64-v3/v4, picked at run time (GCC, x86-64)" ON)
if(SIEVELAB_CPU_CLONES AND NOT SIEVELAB_ARCH AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU"
   AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND NOT SIEVELAB_SANITIZE)
  add_compile_definitions(SIEVELAB_USE_CPU_CLONES)
endif()
if(SIEVELAB_SANITIZE)
  add_compile_definitions(SIEVELAB_NO_FLATTEN)  # (core/util/cpu_clones.hpp)
  add_compile_options(-fsanitize=${SIEVELAB_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${SIEVELAB_SANITIZE})
  # GCC 12's -Wmaybe-uninitialized misfires on std::optional and std::regex internals once ASan
  # instruments them (inside libstdc++ headers). The Release build, uninstrumented, keeps the
  # warning on and is free of it.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
  # every program of an ASan build carries the runtime defaults of cmake/asan_default_options.cpp
  if(SIEVELAB_SANITIZE MATCHES "address")
    add_library(sievelab_asan_defaults OBJECT cmake/asan_default_options.cpp)
    link_libraries(sievelab_asan_defaults)
  endif()
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

add_subdirectory(core)

# The renderer needs an off-screen GL context: OSMesa or EGL.
set(SIEVELAB_HAVE_RENDER OFF)
if(SIEVELAB_BUILD_RENDER)
  find_package(PkgConfig)
  if(PkgConfig_FOUND)
    pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
    pkg_check_modules(EGL IMPORTED_TARGET egl)
  endif()
  find_path(STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb)
  if((OSMESA_FOUND OR EGL_FOUND) AND STB_INCLUDE_DIR)
    set(SIEVELAB_HAVE_RENDER ON)
    add_subdirectory(render)
  else()
    message(STATUS "sievelab: no OSMesa/EGL or stb found - building without the renderer")
  endif()
endif()

if(SIEVELAB_BUILD_APP OR SIEVELAB_BUILD_GUI)
  add_subdirectory(app)
endif()

if(SIEVELAB_BUILD_TESTS)
  find_package(GTest)
  if(GTest_FOUND)
    enable_testing()
    add_subdirectory(tests)
  else()
    message(STATUS "sievelab: GoogleTest not found - building without the tests")
  endif()
endif()

# The Python module links the app's scene library. Not in sanitizer builds: an extension loaded
# into an uninstrumented python needs the sanitizer's runtime preloaded (LD_PRELOAD=libasan.so).
if(SIEVELAB_BUILD_PYTHON)
  if(SIEVELAB_SANITIZE)
    message(STATUS "sievelab: sanitizer build (${SIEVELAB_SANITIZE}) - building without the Python module")
  elseif(NOT TARGET sievelab_app_lib)
    message(STATUS "sievelab: no app library (SIEVELAB_BUILD_APP=OFF) - building without the Python module")
  else()
    add_subdirectory(python)
  endif()
endif()

if(SIEVELAB_BUILD_BENCH)
  add_subdirectory(bench)
endif()
