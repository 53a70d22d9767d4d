cmake_minimum_required(VERSION 3.25)

project(Turmell
  VERSION 0.1.0
  DESCRIPTION "Desktop software for the Turmell-Meter ankle axis measuring device"
  LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)
set(CMAKE_AUTOUIC OFF)

option(TURMELL_BUILD_TESTS "Build the GoogleTest suites" ON)
option(TURMELL_BUILD_BENCHMARKS "Build the Google Benchmark executables" ON)
option(TURMELL_BUILD_GUI "Build the Qt Widgets GUI (turmell_ui and turmell)" ON)
option(TURMELL_BUILD_FIRMWARE "Cross-build the Arduino Mega firmware with avr-gcc" ON)
option(TURMELL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TURMELL_WERROR "Treat compiler warnings as errors" OFF)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(TurmellCompilerSettings)
include(TurmellLayering)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

find_program(TURMELL_CCACHE ccache)
if(TURMELL_CCACHE)
  set(CMAKE_C_COMPILER_LAUNCHER "${TURMELL_CCACHE}")
  set(CMAKE_CXX_COMPILER_LAUNCHER "${TURMELL_CCACHE}")
endif()

# Gui without Widgets: the report module renders PDF pages and chart images headless (offscreen
# platform), so turmell-cli can write reports on a machine without a display.
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Sql SerialPort Concurrent Gui LinguistTools)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Ceres 2.1 REQUIRED)
if(TURMELL_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets 3DCore 3DRender 3DExtras 3DInput Charts
               PrintSupport Test Svg)
endif()

# The version and build facts every executable reports.
configure_file(cmake/TurmellVersion.h.in "${CMAKE_CURRENT_BINARY_DIR}/generated/turmell/Version.h" @ONLY)

add_subdirectory(core)
if(TURMELL_BUILD_GUI)
  add_subdirectory(ui)
endif()
add_subdirectory(app)
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/firmware/CMakeLists.txt")
  add_subdirectory(firmware)
endif()

include(TurmellPackaging)

# Rewrites the layering picture in docs/architecture.md from CMake's own graph of the rooms
# (cmake/CheckLayering.cmake; the architecture_layering test fails while it is stale).
add_custom_target(turmell_architecture_graph
  COMMAND "${CMAKE_COMMAND}" -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK_DIR=${PROJECT_BINARY_DIR}/architecture-graph -DBUILD_GUI=${TURMELL_BUILD_GUI}
          -DMODE=update -P "${PROJECT_SOURCE_DIR}/cmake/CheckLayering.cmake"
  COMMENT "Writing the layering graph into docs/architecture.md"
  VERBATIM)

if(TURMELL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
