cmake_minimum_required(VERSION 3.16)
project(veer_interop_tests C)

# The interop proof. A second, independent DDS implementation (Debian's Cyclone DDS) compiles
# the same .idl files as veer_interfaces (installed under share/veer_interfaces) with its own
# IDL compiler, idlc, and talks to a running Veer stack from veer_cyclone_probe. The Python
# system tests (test_*.py) start the stack and drive the probe. Everything generated is
# written to the build tree.

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

find_package(veer_interfaces REQUIRED)
get_filename_component(VEER_IDL_ROOT "${veer_interfaces_DIR}/.." ABSOLUTE)
find_program(VEER_TEST_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT VEER_TEST_PYTHON)
  find_program(VEER_TEST_PYTHON NAMES python3 REQUIRED)
endif()

find_package(CycloneDDS QUIET)
find_program(VEER_IDLC idlc)
set(VEER_CYCLONE_PROBE "")
if(CycloneDDS_FOUND AND VEER_IDLC)
  # The interface files of veer_interfaces, as installed (pkg/msg/*.idl, pkg/srv/*.idl).
  file(GLOB VEER_IDL_FILES RELATIVE "${VEER_IDL_ROOT}" CONFIGURE_DEPENDS
    "${VEER_IDL_ROOT}/*/msg/*.idl" "${VEER_IDL_ROOT}/*/srv/*.idl")
  list(SORT VEER_IDL_FILES)
  set(VEER_CYCLONE_GEN "${CMAKE_CURRENT_BINARY_DIR}/cyclone_types")
  set(VEER_CYCLONE_SOURCES "")
  set(VEER_CYCLONE_INPUTS "")
  foreach(idl IN LISTS VEER_IDL_FILES)
    string(REGEX REPLACE "\\.idl$" "" stem "${idl}")
    list(APPEND VEER_CYCLONE_SOURCES "${VEER_CYCLONE_GEN}/${stem}.c")
    list(APPEND VEER_CYCLONE_INPUTS "${VEER_IDL_ROOT}/${idl}")
  endforeach()
  # veer_interfaces' own preparation step (include guards, one guard per array typedef,
  # comments dropped) is what makes rosidl's guard-less .idl files compilable one by one.
  set(VEER_PREPARE_IDL "${CMAKE_CURRENT_SOURCE_DIR}/../../interfaces/tools/prepare_idl_for_fastddsgen.py")
  add_custom_command(
    OUTPUT ${VEER_CYCLONE_SOURCES}
    COMMAND ${VEER_TEST_PYTHON} "${CMAKE_CURRENT_SOURCE_DIR}/tools/gen_cyclone_types.py"
      --idlc "${VEER_IDLC}" --prepare "${VEER_PREPARE_IDL}" --idl-root "${VEER_IDL_ROOT}"
      --out "${VEER_CYCLONE_GEN}" ${VEER_IDL_FILES}
    DEPENDS ${VEER_CYCLONE_INPUTS} "${CMAKE_CURRENT_SOURCE_DIR}/tools/gen_cyclone_types.py"
      "${VEER_PREPARE_IDL}"
    COMMENT "Cyclone idlc: the veer_interfaces IDL"
    VERBATIM)
  add_library(veer_cyclone_types STATIC ${VEER_CYCLONE_SOURCES})
  target_include_directories(veer_cyclone_types PUBLIC "${VEER_CYCLONE_GEN}")
  target_link_libraries(veer_cyclone_types PUBLIC CycloneDDS::ddsc)
  target_compile_options(veer_cyclone_types PRIVATE -w)

  add_executable(veer_cyclone_probe src/probe.c)
  target_link_libraries(veer_cyclone_probe PRIVATE veer_cyclone_types m)
  target_compile_options(veer_cyclone_probe PRIVATE -Wall -Wextra)
  set(VEER_CYCLONE_PROBE "$<TARGET_FILE:veer_cyclone_probe>")
else()
  message(STATUS "Cyclone DDS (cyclonedds-dev, cyclonedds-tools) not found: the Cyclone "
    "interop tests will skip")
endif()

include(CTest)
if(BUILD_TESTING)
  # In test/, so that veer_system_tests (tests/CMakeLists.txt globs tests/*/test_*.py) does not
  # pick them up as well.
  file(GLOB INTEROP_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/test_*.py)
  foreach(test_file ${INTEROP_TESTS})
    get_filename_component(test_name ${test_file} NAME_WE)
    add_test(NAME interop_${test_name}
      COMMAND ${VEER_TEST_PYTHON} -m unittest -v ${test_name}
      WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/test)
    set_tests_properties(interop_${test_name} PROPERTIES TIMEOUT 400
      ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;VEER_REPO_ROOT=${CMAKE_CURRENT_SOURCE_DIR}/../..;VEER_CYCLONE_PROBE=${VEER_CYCLONE_PROBE};VEER_IDL_ROOT=${VEER_IDL_ROOT}")
  endforeach()
endif()

install(FILES package.xml DESTINATION share/veer_interop_tests)
if(TARGET veer_cyclone_probe)
  install(TARGETS veer_cyclone_probe RUNTIME DESTINATION lib/veer_interop_tests)
endif()
