# Finds a Python 3 interpreter that can import Debian's rosidl_parser and
# rosidl_adapter (package python3-rosidl) and stores it in VEER_IDL_PYTHON.
#
# The python3 first on PATH may be a separate installation (pyenv) that does
# not see Debian's packages, so /usr/bin/python3 is tried before it. Set
# -DVEER_IDL_PYTHON=/path/to/python3 to choose another interpreter.

set(VEER_IDL_PYTHON "" CACHE FILEPATH "Python 3 interpreter that can import rosidl_parser")

set(_veer_candidates)
if(VEER_IDL_PYTHON)
  list(APPEND _veer_candidates "${VEER_IDL_PYTHON}")
endif()
list(APPEND _veer_candidates /usr/bin/python3)
find_program(_veer_path_python3 NAMES python3 NO_CACHE)
if(_veer_path_python3)
  list(APPEND _veer_candidates "${_veer_path_python3}")
endif()
list(REMOVE_DUPLICATES _veer_candidates)

set(_veer_found "")
foreach(_veer_candidate IN LISTS _veer_candidates)
  if(NOT EXISTS "${_veer_candidate}")
    continue()
  endif()
  execute_process(
    COMMAND "${_veer_candidate}" -c "import rosidl_parser.parser, rosidl_adapter.msg"
    RESULT_VARIABLE _veer_result OUTPUT_QUIET ERROR_QUIET)
  if(_veer_result EQUAL 0)
    set(_veer_found "${_veer_candidate}")
    break()
  endif()
endforeach()

if(NOT _veer_found)
  string(REPLACE ";" ", " _veer_tried "${_veer_candidates}")
  message(FATAL_ERROR
    "veer_interfaces needs a Python 3 interpreter that can import rosidl_parser and "
    "rosidl_adapter, to parse the .idl files. None of these can: ${_veer_tried}. "
    "On Debian install them with `apt-get install python3-rosidl`, or pass "
    "-DVEER_IDL_PYTHON=/path/to/python3.")
endif()
if(VEER_IDL_PYTHON AND NOT VEER_IDL_PYTHON STREQUAL _veer_found)
  message(WARNING "VEER_IDL_PYTHON=${VEER_IDL_PYTHON} cannot import rosidl_parser; using ${_veer_found}")
endif()
set(VEER_IDL_PYTHON "${_veer_found}" CACHE FILEPATH "Python 3 interpreter that can import rosidl_parser" FORCE)
message(STATUS "veer_interfaces: Python for the IDL tools: ${VEER_IDL_PYTHON}")
