# Each tests/python/test_*.py is one ctest test, python.<name>, run by pytest (Debian's
# python3-pytest) from the source root with the built module first on PYTHONPATH.
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest" RESULT_VARIABLE no_pytest OUTPUT_QUIET ERROR_QUIET)
if(NOT no_pytest EQUAL 0)
  message(FATAL_ERROR "${Python3_EXECUTABLE} cannot import pytest (Debian: python3-pytest; see tools/setup.sh)")
endif()
file(GLOB PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(file IN LISTS PYTHON_TESTS)
  get_filename_component(name ${file} NAME_WE)
  string(REGEX REPLACE "^test_" "" name ${name})
  add_test(NAME python.${name}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${file}
           WORKING_DIRECTORY ${GRASPSIM_SOURCE_DIR})
  set_tests_properties(python.${name} PROPERTIES TIMEOUT 300 ENVIRONMENT
    "PYTHONPATH=$<TARGET_FILE_DIR:graspsim_python>;PYTHONDONTWRITEBYTECODE=1;GRASPSIM_BINARY_DIR=${CMAKE_BINARY_DIR}")
endforeach()
