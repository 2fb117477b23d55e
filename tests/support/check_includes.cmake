# cmake -DSOURCE_DIR=... -DMODULE=search -DALLOWED=core,logic,search -P check_includes.cmake
# Fails (naming the file and line) when a header or source of engine module MODULE includes a
# project header of a module not in ALLOWED: the layering of docs/architecture.md, checked at
# test time because every public header lives under one include directory.
cmake_minimum_required(VERSION 3.25)
string(REPLACE "," ";" ALLOWED "${ALLOWED}")
file(GLOB files
  "${SOURCE_DIR}/engine/include/lgp/${MODULE}/*.hpp"
  "${SOURCE_DIR}/engine/src/${MODULE}/*.hpp"
  "${SOURCE_DIR}/engine/src/${MODULE}/*.cpp")
if(NOT files)
  message(FATAL_ERROR "no files of module '${MODULE}' under ${SOURCE_DIR}/engine")
endif()
set(bad "")
foreach(f ${files})
  file(STRINGS "${f}" lines)
  set(n 0)
  foreach(line IN LISTS lines)
    math(EXPR n "${n} + 1")
    if(line MATCHES "^[ \t]*#[ \t]*include[ \t]*[\"<]lgp/([a-z_]+)/")
      if(NOT CMAKE_MATCH_1 IN_LIST ALLOWED)
        file(RELATIVE_PATH rel "${SOURCE_DIR}" "${f}")
        string(APPEND bad "\n  ${rel}:${n}: ${line}")
      endif()
    endif()
  endforeach()
endforeach()
list(JOIN ALLOWED ", " names)
if(bad)
  message(FATAL_ERROR "module '${MODULE}' may include only the headers of ${names}:${bad}")
endif()
list(LENGTH files count)
message(STATUS "module '${MODULE}': ${count} files include only the headers of ${names}")
