# The intended layering of Turmell's rooms, lowest first. A room may use rooms in lower layers
# only; rooms in one layer never use each other. The build refuses a library that declares a use
# against this order (turmell_add_area in core/CMakeLists.txt), and the `architecture_layering`
# test (cmake/CheckLayering.cmake) checks the graph CMake itself generates (`cmake --graphviz`)
# and every #include of another room's header against it, so an include that the declared uses
# do not cover fails CI even where the link happens to succeed.
#
# Data-path order: bytes and files -> frames -> kinematics -> the device model -> what is read
# from it (acquisition), what is computed from it (analysis), what is kept of it (storage) -> the
# clinical workflow over all three (session) and the item models over the records (model) -> the
# documents made from a session (report) -> the views (ui) -> the programs (gui_app, cli).
set(TURMELL_LAYERS
  "io geometry protocol"
  "kinematics"
  "device"
  "acquisition analysis storage"
  "model session"
  "report"
  "ui"
  "gui_app cli")

# The CMake target of each room (the core's areas are turmell_<area>).
set(TURMELL_ROOM_TARGET_ui turmell_ui)
set(TURMELL_ROOM_TARGET_gui_app turmell_gui_app)
set(TURMELL_ROOM_TARGET_cli turmell-cli)

# The folders whose #includes the check reads, per room (the core's areas: their public headers
# core/include/turmell/<area>/ and their private parts core/src/<area>/).
set(TURMELL_ROOM_DIRS_ui "ui/include;ui/src")
set(TURMELL_ROOM_DIRS_gui_app "app/gui")
set(TURMELL_ROOM_DIRS_cli "app/cli")

# The layer index (0 = lowest) of `room` in `out`, or -1 when the room is not in the layering.
function(turmell_layer_of room out)
  set(index 0)
  foreach(layer IN LISTS TURMELL_LAYERS)
    string(REPLACE " " ";" members "${layer}")
    if(room IN_LIST members)
      set(${out} ${index} PARENT_SCOPE)
      return()
    endif()
    math(EXPR index "${index} + 1")
  endforeach()
  set(${out} -1 PARENT_SCOPE)
endfunction()

# Every room, in layer order.
function(turmell_rooms out)
  set(rooms)
  foreach(layer IN LISTS TURMELL_LAYERS)
    string(REPLACE " " ";" members "${layer}")
    list(APPEND rooms ${members})
  endforeach()
  set(${out} ${rooms} PARENT_SCOPE)
endfunction()

function(turmell_room_target room out)
  if(DEFINED TURMELL_ROOM_TARGET_${room})
    set(${out} ${TURMELL_ROOM_TARGET_${room}} PARENT_SCOPE)
  else()
    set(${out} turmell_${room} PARENT_SCOPE)
  endif()
endfunction()

function(turmell_room_dirs room out)
  if(DEFINED TURMELL_ROOM_DIRS_${room})
    set(${out} ${TURMELL_ROOM_DIRS_${room}} PARENT_SCOPE)
  else()
    set(${out} "core/include/turmell/${room};core/src/${room}" PARENT_SCOPE)
  endif()
endfunction()

# Refuses (at configure time) a room that would use a room not below it.
function(turmell_check_uses room)
  turmell_layer_of(${room} own)
  if(own EQUAL -1)
    message(FATAL_ERROR "Room '${room}' is not in TURMELL_LAYERS (cmake/TurmellLayering.cmake).")
  endif()
  foreach(used IN LISTS ARGN)
    turmell_layer_of(${used} theirs)
    if(theirs EQUAL -1)
      message(FATAL_ERROR "Room '${room}' uses '${used}', which is not in TURMELL_LAYERS.")
    endif()
    if(NOT theirs LESS own)
      message(FATAL_ERROR "Room '${room}' (layer ${own}) may not use '${used}' (layer ${theirs}): "
                          "a room uses only rooms below it (cmake/TurmellLayering.cmake).")
    endif()
  endforeach()
endfunction()

# What `cmake --graphviz` draws (scripts/lib.sh configures with it): Turmell's own targets, one
# file. CMake reads these options from the build tree when it writes the graph.
if(NOT CMAKE_SCRIPT_MODE_FILE)
  file(WRITE "${CMAKE_BINARY_DIR}/CMakeGraphVizOptions.cmake"
    "set(GRAPHVIZ_GRAPH_NAME \"Turmell\")\n"
    "set(GRAPHVIZ_EXTERNAL_LIBS FALSE)\n"
    "set(GRAPHVIZ_GENERATE_PER_TARGET FALSE)\n"
    "set(GRAPHVIZ_GENERATE_DEPENDERS FALSE)\n")
endif()
