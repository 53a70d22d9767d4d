# Declares ROOM's USES as turmell_add_area() would (cmake -DSOURCE_DIR= -DROOM= -DUSES= -P).
cmake_minimum_required(VERSION 3.25)
include("${SOURCE_DIR}/cmake/TurmellLayering.cmake")
turmell_check_uses(${ROOM} ${USES})
message(STATUS "Room '${ROOM}' may use ${USES}")
