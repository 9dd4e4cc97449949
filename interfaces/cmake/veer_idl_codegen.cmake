# Build-time code generation for the .idl files of veer_interfaces.
#
# veer_fastddsgen_idl(<pkg/msg/Name.idl> <sources var> <headers var>) adds the
# commands that turn one committed .idl into C++ with fastddsgen:
#   1. tools/prepare_idl_for_fastddsgen.py writes a copy fastddsgen 2.3.0 can
#      read into ${VEER_PREPARED_IDL_DIR} (see that script for why);
#   2. cmake/run_fastddsgen.cmake runs fastddsgen on the copy and keeps
#      Name.h, Name.cxx, NamePubSubTypes.h and NamePubSubTypes.cxx in
#      ${VEER_GENERATED_DIR}/include/pkg/msg/.
# Each step re-runs when its .idl, an .idl it includes or the tool changes.

function(veer_fastddsgen_idl relative sources_var headers_var)
  set(source "${CMAKE_CURRENT_SOURCE_DIR}/${relative}")
  set(prepared "${VEER_PREPARED_IDL_DIR}/${relative}")
  get_filename_component(subfolder "${relative}" DIRECTORY)
  get_filename_component(name "${relative}" NAME_WE)
  set(out "${VEER_GENERATED_DIR}/include/${subfolder}")

  add_custom_command(
    OUTPUT "${prepared}"
    COMMAND "${VEER_IDL_PYTHON}" -B "${CMAKE_CURRENT_SOURCE_DIR}/tools/prepare_idl_for_fastddsgen.py"
            "${source}" "${prepared}" "${relative}"
    DEPENDS "${source}" "${CMAKE_CURRENT_SOURCE_DIR}/tools/prepare_idl_for_fastddsgen.py"
    COMMENT "Preparing ${relative} for fastddsgen"
    VERBATIM)

  # The prepared copies of the files this one includes.
  set(included "")
  file(STRINGS "${source}" include_lines REGEX "^#include \"")
  foreach(line IN LISTS include_lines)
    string(REGEX REPLACE "^#include \"([^\"]+)\".*$" "\\1" include_path "${line}")
    list(APPEND included "${VEER_PREPARED_IDL_DIR}/${include_path}")
  endforeach()
  # An action's copy also includes what its derived structs use.
  if(subfolder MATCHES "/action$")
    list(APPEND included "${VEER_PREPARED_IDL_DIR}/builtin_interfaces/msg/Time.idl"
                         "${VEER_PREPARED_IDL_DIR}/unique_identifier_msgs/msg/UUID.idl")
    list(REMOVE_DUPLICATES included)
  endif()

  set(outputs "${out}/${name}.h" "${out}/${name}.cxx" "${out}/${name}PubSubTypes.h"
              "${out}/${name}PubSubTypes.cxx")
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND "${CMAKE_COMMAND}" "-DFASTDDSGEN=${FASTDDSGEN_EXECUTABLE}"
            "-DIDL_ROOT=${VEER_PREPARED_IDL_DIR}" "-DIDL=${relative}" "-DOUTPUT_DIR=${out}"
            "-DSTAGING_DIR=${CMAKE_CURRENT_BINARY_DIR}/fastddsgen_staging/${subfolder}/${name}"
            -P "${CMAKE_CURRENT_SOURCE_DIR}/cmake/run_fastddsgen.cmake"
    DEPENDS "${prepared}" ${included} "${CMAKE_CURRENT_SOURCE_DIR}/cmake/run_fastddsgen.cmake"
    COMMENT "Running fastddsgen on ${relative}"
    VERBATIM)

  set(${sources_var} ${${sources_var}} "${out}/${name}.cxx" "${out}/${name}PubSubTypes.cxx" PARENT_SCOPE)
  set(${headers_var} ${${headers_var}} "${out}/${name}.h" "${out}/${name}PubSubTypes.h" PARENT_SCOPE)
endfunction()

# veer_generate_type_support(<sources var> <headers var> <tests var>) adds the
# command that runs tools/generate_type_support.py over every .idl file: the
# per-interface trait headers, type_registry_data.cpp and all_types_test.cpp.
function(veer_generate_type_support idl_files sources_var headers_var tests_var)
  set(tool "${CMAKE_CURRENT_SOURCE_DIR}/tools/generate_type_support.py")
  execute_process(
    COMMAND "${VEER_IDL_PYTHON}" -B "${tool}" --idl-root "${CMAKE_CURRENT_SOURCE_DIR}" --print-outputs
    RESULT_VARIABLE result
    OUTPUT_VARIABLE listed
    ERROR_VARIABLE error)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "generate_type_support.py failed:\n${error}")
  endif()
  string(STRIP "${listed}" listed)
  string(REPLACE "\n" ";" listed "${listed}")

  set(outputs "")
  set(sources "")
  set(headers "")
  set(tests "")
  foreach(path IN LISTS listed)
    set(file "${VEER_GENERATED_DIR}/${path}")
    list(APPEND outputs "${file}")
    if(path MATCHES "^include/")
      list(APPEND headers "${file}")
    elseif(path MATCHES "^test/")
      list(APPEND tests "${file}")
    else()
      list(APPEND sources "${file}")
    endif()
  endforeach()

  set(absolute_idl "")
  foreach(relative IN LISTS idl_files)
    list(APPEND absolute_idl "${CMAKE_CURRENT_SOURCE_DIR}/${relative}")
  endforeach()
  file(GLOB tool_files CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/tools/*.py")

  add_custom_command(
    OUTPUT ${outputs}
    COMMAND "${VEER_IDL_PYTHON}" -B "${tool}" --idl-root "${CMAKE_CURRENT_SOURCE_DIR}"
            --output-dir "${VEER_GENERATED_DIR}"
    DEPENDS ${absolute_idl} ${tool_files}
    COMMENT "Generating veer_interfaces type support"
    VERBATIM)

  set(${sources_var} ${sources} PARENT_SCOPE)
  set(${headers_var} ${headers} PARENT_SCOPE)
  set(${tests_var} ${tests} PARENT_SCOPE)
endfunction()
