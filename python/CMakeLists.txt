# The Python module: python/boidloop (pure Python) and _boidloop (pybind11), assembled in
# <build>/python/boidloop so that PYTHONPATH=<build>/python imports it from the build tree.

pybind11_add_module(_boidloop MODULE ${CMAKE_CURRENT_SOURCE_DIR}/src/module.cpp
                    ${CMAKE_CURRENT_SOURCE_DIR}/src/params_bindings.cpp
                    ${CMAKE_CURRENT_SOURCE_DIR}/src/state_bindings.cpp
                    ${CMAKE_CURRENT_SOURCE_DIR}/src/samples_bindings.cpp
                    ${CMAKE_CURRENT_SOURCE_DIR}/src/analysis_bindings.cpp
                    ${CMAKE_CURRENT_SOURCE_DIR}/src/mode_bindings.cpp
                    ${CMAKE_CURRENT_SOURCE_DIR}/src/simulation_bindings.cpp
                    ${CMAKE_CURRENT_SOURCE_DIR}/src/run_bindings.cpp)
target_link_libraries(_boidloop PRIVATE boidloop_io)
set(BOIDLOOP_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/boidloop)
set_target_properties(_boidloop PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${BOIDLOOP_PYTHON_PACKAGE_DIR})

# The static libraries go into a shared object, so they are compiled position independent;
# -fno-semantic-interposition keeps the code the same as in the executables (calls within a
# library may still be inlined). The arithmetic, and so every bit, is unchanged, and so is the
# step time (step_bench BM_StepFixedRadius/N:400/threads:1: 59.2-60.1 us of CPU either way).
foreach(lib boidloop_core boidloop_analysis boidloop_io)
  set_target_properties(${lib} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_options(${lib} PRIVATE -fno-semantic-interposition)
endforeach()

file(GLOB BOIDLOOP_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/boidloop/*.py)
foreach(file ${BOIDLOOP_PYTHON_FILES})
  get_filename_component(name ${file} NAME)
  add_custom_command(OUTPUT ${BOIDLOOP_PYTHON_PACKAGE_DIR}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy ${file} ${BOIDLOOP_PYTHON_PACKAGE_DIR}/${name}
                     DEPENDS ${file})
  list(APPEND BOIDLOOP_PYTHON_COPIES ${BOIDLOOP_PYTHON_PACKAGE_DIR}/${name})
endforeach()
add_custom_target(boidloop_python_files ALL DEPENDS ${BOIDLOOP_PYTHON_COPIES})
add_dependencies(_boidloop boidloop_python_files)
