# turmell_add_test(<name> SOURCES ... [LIBS ...] [GUI] [TIMEOUT s] [LABELS ...] [ENVIRONMENT ...])
#
# One GoogleTest executable per area, registered with CTest as one test. Tests link the
# libraries (never re-list their sources) and the support library, which brings the single
# Q(Core|)Application main, the Eigen matchers and the test data location.
#   GUI          link the QApplication main and run with QT_QPA_PLATFORM=offscreen
#   XVFB         run under xvfb-run (3D views); implies GUI
function(turmell_add_test name)
  cmake_parse_arguments(T "GUI;XVFB" "TIMEOUT" "SOURCES;LIBS;LABELS;ENVIRONMENT" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  turmell_target_settings(${name})
  if(T_GUI OR T_XVFB)
    target_link_libraries(${name} PRIVATE Turmell::test_support_gui)
  else()
    target_link_libraries(${name} PRIVATE Turmell::test_support)
  endif()
  target_link_libraries(${name} PRIVATE ${T_LIBS})

  set(command $<TARGET_FILE:${name}>)
  if(T_XVFB)
    find_program(TURMELL_XVFB_RUN xvfb-run REQUIRED)
    set(command ${TURMELL_XVFB_RUN} -a -s "-screen 0 1280x800x24" $<TARGET_FILE:${name}>)
  endif()
  add_test(NAME ${name} COMMAND ${command})

  set(env ${T_ENVIRONMENT})
  if(T_GUI AND NOT T_XVFB)
    list(APPEND env QT_QPA_PLATFORM=offscreen)
  endif()
  if(T_XVFB)
    list(APPEND env QT3D_RENDERER=opengl)
  endif()
  if(T_GUI OR T_XVFB)
    # Mesa and Qt report leaks that are not ours (see docs/development.md).
    list(APPEND env ASAN_OPTIONS=detect_leaks=0)
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  set_tests_properties(${name} PROPERTIES TIMEOUT ${T_TIMEOUT} ENVIRONMENT "${env}")
  if(T_LABELS)
    set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}")
  endif()
  if(DEFINED TURMELL_TEST_COST_${name})  # tests/CMakeLists.txt: the long ones first
    set_tests_properties(${name} PROPERTIES COST ${TURMELL_TEST_COST_${name}})
  endif()
endfunction()

# turmell_add_benchmark(<name> SOURCES ... [LIBS ...])
# A Google Benchmark executable. CTest runs it once, briefly, as a smoke test (label "benchmark")
# so that it keeps working; the numbers in docs come from Release builds run by hand.
function(turmell_add_benchmark name)
  cmake_parse_arguments(B "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${B_SOURCES})
  turmell_target_settings(${name})
  target_link_libraries(${name} PRIVATE benchmark::benchmark ${B_LIBS})
  target_compile_definitions(${name} PRIVATE
    TURMELL_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
  add_test(NAME ${name}_smoke COMMAND ${name} --benchmark_min_time=0.01)
  set_tests_properties(${name}_smoke PROPERTIES LABELS benchmark TIMEOUT 600
    ENVIRONMENT TURMELL_BENCHMARK_SMOKE=1)
  if(DEFINED TURMELL_TEST_COST_${name}_smoke)
    set_tests_properties(${name}_smoke PROPERTIES COST ${TURMELL_TEST_COST_${name}_smoke})
  endif()
endfunction()
