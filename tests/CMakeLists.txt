find_package(GTest 1.12 REQUIRED)
include(TurmellTesting)

add_subdirectory(support)

# One folder per area; each adds its executables with turmell_add_test().
set(TURMELL_TEST_AREAS
  geometry kinematics protocol device acquisition analysis model storage session report firmware
  cli packaging)
if(TURMELL_BUILD_GUI)
  list(APPEND TURMELL_TEST_AREAS ui app)
endif()
foreach(area IN LISTS TURMELL_TEST_AREAS)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt")
    add_subdirectory(${area})
  endif()
endforeach()

if(TURMELL_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(benchmarks)
endif()
