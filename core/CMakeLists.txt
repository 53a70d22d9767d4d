# The core: the device, maths, storage and reporting logic, one static library per area
# (turmell_<area>, alias Turmell::<area>). Qt Core/Sql/Gui, Eigen and Ceres; never Qt Widgets
# (logic never depends on the GUI). Each area declares the areas it uses; the uses must follow the
# layering in cmake/TurmellLayering.cmake, and what an area includes must be covered by them (the
# architecture_layering test). docs/architecture.md shows the graph.

# turmell_add_area(<area> [USES <areas...>] [PUBLIC_LIBS <libs...>] [PRIVATE_LIBS <libs...>])
# Creates turmell_<area> with the core's public headers and the area's private ones. Sources are
# added by the area's CMakeLists.txt with target_sources(turmell_<area> PRIVATE ...).
function(turmell_add_area area)
  cmake_parse_arguments(A "" "" "USES;PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  turmell_check_uses(${area} ${A_USES})
  set(target turmell_${area})
  add_library(${target} STATIC)
  add_library(Turmell::${area} ALIAS ${target})
  turmell_target_settings(${target})
  target_include_directories(${target}
    PUBLIC
      "${PROJECT_SOURCE_DIR}/core/include"
      "${PROJECT_BINARY_DIR}/generated"
    PRIVATE
      "${PROJECT_SOURCE_DIR}/core/src")
  foreach(used IN LISTS A_USES)
    target_link_libraries(${target} PUBLIC Turmell::${used})
  endforeach()
  target_link_libraries(${target} PUBLIC ${A_PUBLIC_LIBS} PRIVATE ${A_PRIVATE_LIBS})
endfunction()

# Areas are listed in data-path order: bytes -> frames -> lengths -> poses -> axes -> records.
set(TURMELL_CORE_AREAS
  io geometry kinematics protocol device acquisition analysis model storage session report)
foreach(area IN LISTS TURMELL_CORE_AREAS)
  add_subdirectory(src/${area})
endforeach()

# Turmell::core: every area but the report, for the tests and tools that exercise the core as a
# whole. The programs and the views link the areas they use, by name.
add_library(turmell_core INTERFACE)
add_library(Turmell::core ALIAS turmell_core)
target_link_libraries(turmell_core INTERFACE
  Turmell::io Turmell::geometry Turmell::kinematics Turmell::protocol Turmell::device
  Turmell::acquisition Turmell::analysis Turmell::model Turmell::storage Turmell::session)
