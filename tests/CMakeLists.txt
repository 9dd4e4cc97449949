cmake_minimum_required(VERSION 3.16)
project(veer_system_tests NONE)

# System tests start real `veer` processes; they need the installed workspace on PATH, which
# colcon test gives (it sources the install of the dependencies).
include(CTest)
if(BUILD_TESTING)
  find_program(VEER_TEST_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
  if(NOT VEER_TEST_PYTHON)
    find_program(VEER_TEST_PYTHON NAMES python3 REQUIRED)
  endif()
  file(GLOB SYSTEM_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/test_*.py)
  foreach(test_file ${SYSTEM_TESTS})
    get_filename_component(test_name ${test_file} NAME_WE)
    get_filename_component(test_dir ${test_file} DIRECTORY)
    add_test(NAME ${test_name}
      COMMAND ${VEER_TEST_PYTHON} -m unittest -v ${test_name}
      WORKING_DIRECTORY ${test_dir})
    set_tests_properties(${test_name} PROPERTIES TIMEOUT 600
      ENVIRONMENT "VEER_REPO_ROOT=${CMAKE_CURRENT_SOURCE_DIR}/..")
  endforeach()
endif()
