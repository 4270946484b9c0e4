# install.consumer (install_test.cmake): the installed tree, an outside project built against
# it, the installed tools and Python module. Not in sanitizer builds, whose static libraries
# would need the sanitizer runtime linked into the outside project.
if(NOT GRASPSIM_SANITIZE AND NOT GRASPSIM_FUZZ)
  set(python_args -DPYTHON= -DPYTHON_DIR=)
  if(GRASPSIM_PYTHON)
    set(python_args -DPYTHON=${Python3_EXECUTABLE} -DPYTHON_DIR=${GRASPSIM_PYTHON_INSTALL_DIR})
  endif()
  add_test(NAME install.consumer
           COMMAND ${CMAKE_COMMAND} -DBINARY_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${GRASPSIM_SOURCE_DIR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test -DLIBDIR=${CMAKE_INSTALL_LIBDIR}
                   -DGENERATOR=${CMAKE_GENERATOR} -DCXX=${CMAKE_CXX_COMPILER}
                   -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER} ${python_args}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
  set_tests_properties(install.consumer PROPERTIES TIMEOUT 600)
endif()
