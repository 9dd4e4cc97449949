# Runs fastddsgen on one .idl file and keeps only the files of that .idl.
#
# fastddsgen also regenerates every .idl the file includes, into the same
# folder; those copies would race with the runs for the included files
# themselves. So it writes into a private staging folder, and only the four
# files of the .idl given are copied to the output folder.
#
# Variables (-D): FASTDDSGEN, IDL_ROOT (the include root), IDL (pkg/msg/Name.idl,
# relative to IDL_ROOT), OUTPUT_DIR, STAGING_DIR.

get_filename_component(name "${IDL}" NAME_WE)
file(REMOVE_RECURSE "${STAGING_DIR}")
file(MAKE_DIRECTORY "${STAGING_DIR}/tmp")
# The path must be relative and without "./": fastddsgen emits nothing for a
# file that includes others when it is named "./pkg/msg/Name.idl".
execute_process(
  COMMAND "${FASTDDSGEN}" -typeros2 -cs -replace -I "${IDL_ROOT}" -t "${STAGING_DIR}/tmp"
          -d "${STAGING_DIR}" "${IDL}"
  WORKING_DIRECTORY "${IDL_ROOT}"
  RESULT_VARIABLE result
  OUTPUT_VARIABLE output
  ERROR_VARIABLE output)

set(files "${name}.h" "${name}.cxx" "${name}PubSubTypes.h" "${name}PubSubTypes.cxx")
set(missing "")
foreach(file IN LISTS files)
  if(NOT EXISTS "${STAGING_DIR}/${file}")
    list(APPEND missing "${file}")
  endif()
endforeach()
if(NOT result EQUAL 0 OR missing OR output MATCHES "error:|Exception")
  message(FATAL_ERROR "fastddsgen failed on ${IDL} (missing: ${missing}):\n${output}")
endif()

file(MAKE_DIRECTORY "${OUTPUT_DIR}")
foreach(file IN LISTS files)
  file(COPY_FILE "${STAGING_DIR}/${file}" "${OUTPUT_DIR}/${file}")
endforeach()
file(REMOVE_RECURSE "${STAGING_DIR}")
