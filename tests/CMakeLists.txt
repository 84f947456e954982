find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per layer; one test file per source file.
function(boidloop_layer_tests layer)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(test_${layer} ${sources})
  target_link_libraries(test_${layer} PRIVATE ${ARGN} GTest::gtest_main)
  target_include_directories(test_${layer} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(test_${layer} PRIVATE BOIDLOOP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(TARGET boidloop)
    target_compile_definitions(test_${layer} PRIVATE BOIDLOOP_EXE="$<TARGET_FILE:boidloop>"
                                                      BOIDLOOP_BUILD_DIR="${CMAKE_BINARY_DIR}")
    add_dependencies(test_${layer} boidloop_help_files)
  endif()
  gtest_discover_tests(test_${layer} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

boidloop_layer_tests(core boidloop_analysis)
boidloop_layer_tests(analysis boidloop_analysis)
if(BOIDLOOP_APPS)
  boidloop_layer_tests(io boidloop_io)
  boidloop_layer_tests(render boidloop_render)
  boidloop_layer_tests(sweep boidloop_sweep)
  boidloop_layer_tests(cli boidloop_cli)
  # Not one file per source: the commands tried as a careless or hostile user would, killed at
  # random moments, fed generated and broken inputs.
  boidloop_layer_tests(robustness boidloop_cli)
endif()

# GSD trajectories as Debian's python3-gsd (gsd.hoomd) reads them: gsd_fixture writes a trajectory
# and the values it holds, then pytest compares the two.
if(BOIDLOOP_APPS)
  set(BOIDLOOP_PYTHON /usr/bin/python3 CACHE FILEPATH "Python with gsd, numpy and pytest")
  add_executable(gsd_fixture ${CMAKE_CURRENT_SOURCE_DIR}/python/gsd_fixture.cpp)
  target_link_libraries(gsd_fixture PRIVATE boidloop_io)
  set(gsd_fixture_dir ${CMAKE_CURRENT_BINARY_DIR}/python_gsd)
  add_test(NAME python_gsd_fixture COMMAND gsd_fixture ${gsd_fixture_dir})
  set_tests_properties(python_gsd_fixture PROPERTIES FIXTURES_SETUP gsd_python_fixture)
  add_test(NAME python_gsd_read
           COMMAND ${BOIDLOOP_PYTHON} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/python/test_gsd_read.py)
  set_tests_properties(python_gsd_read PROPERTIES
    FIXTURES_REQUIRED gsd_python_fixture
    ENVIRONMENT "BOIDLOOP_GSD_FIXTURE=${gsd_fixture_dir};BOIDLOOP_GSD_FIXTURE_EXE=$<TARGET_FILE:gsd_fixture>;PYTHONDONTWRITEBYTECODE=1"
    TIMEOUT 300)
endif()

# `cmake --install` of this build into a folder of the build: the command, its man page and its
# bash completion, each naming every command.
if(TARGET boidloop)
  add_test(NAME cli_install
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/install_check.sh ${CMAKE_COMMAND}
                   ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/install_check)
  set_tests_properties(cli_install PROPERTIES TIMEOUT 120)
endif()

# The trajectory of `boidloop run` as gsd.hoomd reads it, each field against the run's CSVs.
if(BOIDLOOP_APPS)
  add_test(NAME python_gsd_run
           COMMAND ${BOIDLOOP_PYTHON} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/python/test_run_trajectory.py)
  set_tests_properties(python_gsd_run PROPERTIES
    ENVIRONMENT "BOIDLOOP_EXE=$<TARGET_FILE:boidloop>;PYTHONDONTWRITEBYTECODE=1;OMP_NUM_THREADS=2;OMP_WAIT_POLICY=passive"
    TIMEOUT 300)
endif()

# The Python module's pytest suite (python/tests): boidloop imported from the build tree, the
# boidloop command for the reference run its states are compared with, and this build tree for
# the pip install test. Passive OpenMP waits: idle OpenMP threads otherwise spin after each
# parallel region, and on a machine busy with the other tests they take the cores the stepping
# thread needs (a two-thread run was tens of times slower than a one-thread run).
if(BOIDLOOP_PYTHON_MODULE)
  add_test(NAME python_module
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${PROJECT_SOURCE_DIR}/python/tests)
  set_tests_properties(python_module PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;BOIDLOOP_EXE=$<TARGET_FILE:boidloop>;BOIDLOOP_BUILD_DIR=${CMAKE_BINARY_DIR};PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg;OMP_NUM_THREADS=2;OMP_WAIT_POLICY=passive"
    TIMEOUT 300)
endif()

# The paper's findings on the data of `boidloop paper all --quick` (docs/reproduction.md): the
# run starts from an empty folder (so that no run of an older binary is reused), then pytest reads
# its tables.
if(BOIDLOOP_APPS)
  set(paper_quick_dir ${CMAKE_CURRENT_BINARY_DIR}/paper_quick)
  add_test(NAME paper_quick_clean COMMAND ${CMAKE_COMMAND} -E rm -rf ${paper_quick_dir})
  set_tests_properties(paper_quick_clean PROPERTIES FIXTURES_SETUP paper_quick_empty)
  add_test(NAME paper_quick_run
           COMMAND $<TARGET_FILE:boidloop> paper all --quick --quiet --out ${paper_quick_dir})
  set_tests_properties(paper_quick_run PROPERTIES
    FIXTURES_REQUIRED paper_quick_empty FIXTURES_SETUP paper_quick_data TIMEOUT 600
    ENVIRONMENT "BOIDLOOP_PYTHON=${BOIDLOOP_PYTHON}")
  # The studies beyond the paper, --quick, in a directory of their own.
  set(studies_quick_dir ${CMAKE_CURRENT_BINARY_DIR}/studies_quick)
  add_test(NAME studies_quick_clean COMMAND ${CMAKE_COMMAND} -E rm -rf ${studies_quick_dir})
  set_tests_properties(studies_quick_clean PROPERTIES FIXTURES_SETUP studies_quick_empty)
  foreach(study soft_quarter locomotion noise)
    add_test(NAME paper_${study}_quick
             COMMAND $<TARGET_FILE:boidloop> paper ${study} --quick --quiet --out ${studies_quick_dir})
    set_tests_properties(paper_${study}_quick PROPERTIES
      FIXTURES_REQUIRED studies_quick_empty TIMEOUT 300 RESOURCE_LOCK studies_quick
      ENVIRONMENT "BOIDLOOP_PYTHON=${BOIDLOOP_PYTHON}")
  endforeach()
  add_test(NAME paper_findings
           COMMAND ${BOIDLOOP_PYTHON} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/python/test_paper_findings.py)
  set_tests_properties(paper_findings PROPERTIES
    FIXTURES_REQUIRED paper_quick_data
    ENVIRONMENT "BOIDLOOP_PAPER_OUT=${paper_quick_dir};PYTHONDONTWRITEBYTECODE=1"
    TIMEOUT 300)
endif()

# The viewer in a browser (web/tests): Debian's chromium, headless, through playwright-core from
# npm. Needs the WebAssembly build (emscripten) and chromium; without either the test reports
# itself skipped and says why.
if(BOIDLOOP_APPS)
  find_program(BOIDLOOP_CHROMIUM chromium)
  find_program(BOIDLOOP_NODE node)
  if(BOIDLOOP_WEB AND BOIDLOOP_CHROMIUM AND BOIDLOOP_NODE)
    add_test(NAME web_browser COMMAND bash ${PROJECT_SOURCE_DIR}/web/tests/run.sh)
    set_tests_properties(web_browser PROPERTIES
      ENVIRONMENT "BOIDLOOP_EXE=$<TARGET_FILE:boidloop>;BOIDLOOP_WEB_DIR=${BOIDLOOP_WEB_DIR};BOIDLOOP_CHROMIUM=${BOIDLOOP_CHROMIUM};BOIDLOOP_TEST_TMP=${CMAKE_CURRENT_BINARY_DIR}"
      # Seven files, each with its own chromium; about 4 minutes on a loaded 2-core machine.
      TIMEOUT 900)
  else()
    if(NOT BOIDLOOP_WEB)
      set(_why "no emscripten (emcmake) found, or BOIDLOOP_WEB=OFF")
    elseif(NOT BOIDLOOP_CHROMIUM)
      set(_why "no chromium found")
    else()
      set(_why "no node found")
    endif()
    add_test(NAME web_browser COMMAND ${CMAKE_COMMAND} -E echo "web_browser skipped: ${_why}")
    set_tests_properties(web_browser PROPERTIES SKIP_REGULAR_EXPRESSION "skipped")
  endif()
endif()
