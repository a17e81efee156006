# python: the `sievelab` Python module (pybind11 + NumPy) over the core, the app's scene library
# and, when built, the off-screen renderer. Added by the top-level file; skipped with a message
# when Python's development files, pybind11 or NumPy are missing. The package is laid out in
# BUILD/python/sievelab, importable with PYTHONPATH=BUILD/python; `cmake --install BUILD
# --component python` puts it into SIEVELAB_PYTHON_INSTALL_DIR under the prefix.

# The Debian interpreter, where python3-numpy and pybind11-dev are (a pyenv or conda python first
# on PATH would not have them); -DPython3_EXECUTABLE=... picks another.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the Python the module is built for")
endif()
find_package(Python3 3.8 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy" RESULT_VARIABLE SIEVELAB_NUMPY_MISSING
                  OUTPUT_QUIET ERROR_QUIET)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND OR SIEVELAB_NUMPY_MISSING)
  message(STATUS "sievelab: no python3-dev, pybind11-dev or python3-numpy for ${Python3_EXECUTABLE} - "
                 "building without the Python module")
  set(SIEVELAB_HAVE_PYTHON OFF PARENT_SCOPE)
  return()
endif()
set(SIEVELAB_HAVE_PYTHON ON PARENT_SCOPE)
message(STATUS "sievelab: Python module for ${Python3_EXECUTABLE} (${Python3_VERSION})")

# A shared module links the static libraries: they are built position-independent, without
# semantic interposition, so that their code is that of the default PIE build.
foreach(lib sievelab_core sievelab_app_lib sievelab_render)
  if(TARGET ${lib})
    set_target_properties(${lib} PROPERTIES POSITION_INDEPENDENT_CODE ON)
    target_compile_options(${lib} PRIVATE -fno-semantic-interposition)
  endif()
endforeach()

set(SIEVELAB_PYTHON_SOURCES src/module.cpp src/scripted_run.cpp src/errors.cpp src/arrays.cpp src/sample_types.cpp)
if(TARGET sievelab_render)
  list(APPEND SIEVELAB_PYTHON_SOURCES src/frame.cpp)
endif()
# NO_EXTRAS: no LTO and no strip; the module's own code is glue, the physics is in the static
# libraries, built as for the command line.
pybind11_add_module(sievelab_python MODULE NO_EXTRAS ${SIEVELAB_PYTHON_SOURCES})
target_link_libraries(sievelab_python PRIVATE sievelab_app_lib)
sievelab_target_defaults(sievelab_python)
set(SIEVELAB_PYTHON_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/sievelab)
set_target_properties(sievelab_python PROPERTIES OUTPUT_NAME _sievelab
                      LIBRARY_OUTPUT_DIRECTORY ${SIEVELAB_PYTHON_PACKAGE_DIR})
configure_file(sievelab/__init__.py ${SIEVELAB_PYTHON_PACKAGE_DIR}/__init__.py COPYONLY)

# Where the package goes under the prefix: the interpreter's own site folder relative to its data
# prefix (Debian: lib/python3.11/dist-packages, on sys.path for /usr/local and /usr).
execute_process(
  COMMAND ${Python3_EXECUTABLE} -c
          "import os, sysconfig; print(os.path.relpath(sysconfig.get_path('platlib'), sysconfig.get_path('data')))"
  OUTPUT_VARIABLE SIEVELAB_PYTHON_SITE OUTPUT_STRIP_TRAILING_WHITESPACE)
set(SIEVELAB_PYTHON_INSTALL_DIR "${SIEVELAB_PYTHON_SITE}" CACHE STRING
    "where `cmake --install --component python` puts the sievelab package (relative: under the prefix)")
install(TARGETS sievelab_python LIBRARY DESTINATION ${SIEVELAB_PYTHON_INSTALL_DIR}/sievelab COMPONENT python)
install(FILES sievelab/__init__.py DESTINATION ${SIEVELAB_PYTHON_INSTALL_DIR}/sievelab COMPONENT python)
# the presets travel with the package (__init__.py points SIEVELAB_SCENES_DIR at them)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/assets/scenes/ DESTINATION ${SIEVELAB_PYTHON_INSTALL_DIR}/sievelab/scenes
        COMPONENT python FILES_MATCHING PATTERN "*.toml")

# pytest under ctest, one test per file (label "python"); the CLI is there to compare with.
if(SIEVELAB_BUILD_TESTS AND TARGET sievelab)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest" RESULT_VARIABLE SIEVELAB_PYTEST_MISSING
                  OUTPUT_QUIET ERROR_QUIET)
  if(SIEVELAB_PYTEST_MISSING)
    message(STATUS "sievelab: no python3-pytest - the Python module's tests are not registered")
    return()
  endif()
  file(GLOB SIEVELAB_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(test_file ${SIEVELAB_PYTHON_TESTS})
    get_filename_component(test_name ${test_file} NAME_WE)
    add_test(NAME python.${test_name}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file})
    set_tests_properties(python.${test_name} PROPERTIES LABELS python TIMEOUT 600 ENVIRONMENT
      "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};PYTHONDONTWRITEBYTECODE=1;SIEVELAB_CLI=$<TARGET_FILE:sievelab>;SIEVELAB_SOURCE_DIR=${PROJECT_SOURCE_DIR};MPLBACKEND=Agg;SIEVELAB_BED_CACHE=${PROJECT_BINARY_DIR}/test-bed-cache")
  endforeach()
endif()
