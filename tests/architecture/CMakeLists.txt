# The layering of the rooms (cmake/TurmellLayering.cmake, docs/architecture.md): the tree's own
# graph and includes pass the check, and the check refuses what it exists to refuse.
set(check "${PROJECT_SOURCE_DIR}/cmake/CheckLayering.cmake")
set(common -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBUILD_GUI=${TURMELL_BUILD_GUI})

add_test(NAME architecture_layering
         COMMAND "${CMAKE_COMMAND}" ${common} "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/tree"
                 -P "${check}")

# A geometry file that includes a session header: geometry (layer 0) does not use the session.
add_test(NAME architecture_layering_refuses_a_wrong_way_include
         COMMAND "${CMAKE_COMMAND}" ${common} "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/wrong-way"
                 "-DINCLUDE_ROOT=${CMAKE_CURRENT_SOURCE_DIR}/wrong-way" -P "${check}")
set_tests_properties(architecture_layering_refuses_a_wrong_way_include PROPERTIES
  PASS_REGULAR_EXPRESSION
  "core/src/geometry/WrongWay.cpp \\(room geometry\\) includes turmell/session/SessionAnalysis.h, but geometry does not use session")

# A session file that includes the analysis' private header: allowed by the layers, refused
# because core/src/<area>/ is the area's own.
add_test(NAME architecture_layering_refuses_a_private_header
         COMMAND "${CMAKE_COMMAND}" ${common} "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/private"
                 "-DINCLUDE_ROOT=${CMAKE_CURRENT_SOURCE_DIR}/private-header" -P "${check}")
set_tests_properties(architecture_layering_refuses_a_private_header PROPERTIES
  PASS_REGULAR_EXPRESSION
  "core/src/session/PrivateHeader.cpp includes analysis/PoeResidual.h, a private header of analysis")

# A room declaring a use against the layers stops the configure.
add_test(NAME architecture_layering_refuses_a_wrong_way_use
         COMMAND "${CMAKE_COMMAND}" -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DROOM=storage
                 -DUSES=session -P "${CMAKE_CURRENT_SOURCE_DIR}/DeclareUses.cmake")
set_tests_properties(architecture_layering_refuses_a_wrong_way_use PROPERTIES
  PASS_REGULAR_EXPRESSION
  "Room 'storage' \\(layer 3\\) may not use 'session' \\(layer 4\\)")

# No source file of core/, ui/ or app/ over 600 lines; and the check refuses a longer one (the
# private-header fixture's 4-line file against a limit of 3).
add_test(NAME architecture_files_are_short
         COMMAND "${CMAKE_COMMAND}" -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -P "${PROJECT_SOURCE_DIR}/cmake/CheckFileLength.cmake")
add_test(NAME architecture_files_are_short_refuses_a_long_file
         COMMAND "${CMAKE_COMMAND}" "-DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/private-header"
                 -DMAX_LINES=3 -P "${PROJECT_SOURCE_DIR}/cmake/CheckFileLength.cmake")
set_tests_properties(architecture_files_are_short_refuses_a_long_file PROPERTIES
  PASS_REGULAR_EXPRESSION "core/src/session/PrivateHeader.cpp: 4 lines")

set_tests_properties(architecture_layering architecture_layering_refuses_a_wrong_way_include
  architecture_layering_refuses_a_private_header architecture_layering_refuses_a_wrong_way_use
  architecture_files_are_short architecture_files_are_short_refuses_a_long_file
  PROPERTIES TIMEOUT 120 LABELS architecture)
