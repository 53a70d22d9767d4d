# Keeps translations/turmell_es.ts in step with the sources.
#
#   cmake -DLUPDATE=<lupdate> -DTS=<file.ts> -DSOURCE_DIRS=<dir;dir> [-DINCLUDE_DIRS=<dir;dir>]
#         -DWORK_DIR=<dir> -DMODE=check|update -P CheckTranslations.cmake
#
# INCLUDE_DIRS lets lupdate read the headers that sources outside them include (without them it
# cannot tell which namespace a class is in, and the contexts miss their namespace).
#
# check:  runs lupdate over the sources into a copy of the .ts and fails when the copy has
#         unfinished, vanished or obsolete messages, or differs from the committed file (the
#         sources changed and nobody ran the update).
# update: runs lupdate over the sources into the .ts itself, dropping obsolete messages; new
#         messages then need their Spanish text (type="unfinished" until translated).
# Locations are left out (-locations none) so that moving code does not change the file.
foreach(var LUPDATE TS SOURCE_DIRS)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "CheckTranslations.cmake: ${var} is not set")
  endif()
endforeach()
if(NOT DEFINED MODE)
  set(MODE check)
endif()
set(include_args)
foreach(dir IN LISTS INCLUDE_DIRS)
  list(APPEND include_args "-I${dir}")
endforeach()

if(MODE STREQUAL "update")
  execute_process(COMMAND "${LUPDATE}" -silent -locations none -no-obsolete ${include_args} ${SOURCE_DIRS} -ts "${TS}"
                  RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "lupdate failed (${rc})")
  endif()
  file(READ "${TS}" text)
  string(REGEX MATCHALL "type=\"unfinished\"" unfinished "${text}")
  list(LENGTH unfinished n)
  message(STATUS "${TS} updated; ${n} message(s) still need a translation")
  return()
endif()

file(MAKE_DIRECTORY "${WORK_DIR}")
get_filename_component(name "${TS}" NAME)
set(copy "${WORK_DIR}/${name}")
file(COPY_FILE "${TS}" "${copy}")
execute_process(COMMAND "${LUPDATE}" -silent -locations none ${include_args} ${SOURCE_DIRS} -ts "${copy}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "lupdate failed (${rc}): ${out}${err}")
endif()

file(READ "${copy}" text)
set(problems "")
foreach(kind unfinished vanished obsolete)
  string(REGEX MATCHALL "<source>[^<]*</source>[^<]*(<comment>[^<]*</comment>[^<]*)?<translation type=\"${kind}\"" hits "${text}")
  list(LENGTH hits n)
  if(n GREATER 0)
    string(APPEND problems "${n} ${kind} message(s):\n")
    foreach(hit IN LISTS hits)
      string(REGEX REPLACE "<source>([^<]*)</source>.*" "\\1" source "${hit}")
      string(APPEND problems "  ${source}\n")
    endforeach()
  endif()
endforeach()
file(READ "${TS}" committed)
if(NOT problems STREQUAL "")
  message(FATAL_ERROR "${TS} is not complete:\n${problems}"
          "Run `cmake --build <build> --target turmell_update_translations` and translate.")
endif()
if(NOT text STREQUAL committed)
  message(FATAL_ERROR "${TS} is out of date with the sources; run "
          "`cmake --build <build> --target turmell_update_translations`.")
endif()
message(STATUS "${TS}: complete and up to date")
