cmake_minimum_required(VERSION 3.22)
project(veer_interfaces VERSION 0.1.0 LANGUAGES CXX)

# The message and service types of Veer. The committed .idl files (produced
# from the .msg and .srv files by rosidl_adapter) are compiled at build time:
# fastddsgen makes the C++ types and their PubSubTypes, and
# tools/generate_type_support.py makes the trait headers, the type registry
# and the type hashes. Nothing generated is written to the source tree.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_package(yaml-cpp REQUIRED)
find_program(FASTDDSGEN_EXECUTABLE fastddsgen REQUIRED)
include(cmake/veer_idl_python.cmake)
include(cmake/veer_idl_codegen.cmake)

set(VEER_GENERATED_DIR "${CMAKE_CURRENT_BINARY_DIR}/generated")
set(VEER_PREPARED_IDL_DIR "${CMAKE_CURRENT_BINARY_DIR}/fastddsgen_idl")

file(GLOB VEER_IDL_FILES RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/*/msg/*.idl" "${CMAKE_CURRENT_SOURCE_DIR}/*/srv/*.idl"
  "${CMAKE_CURRENT_SOURCE_DIR}/*/action/*.idl")
list(SORT VEER_IDL_FILES)

set(VEER_FASTDDSGEN_SOURCES "")
set(VEER_FASTDDSGEN_HEADERS "")
foreach(idl IN LISTS VEER_IDL_FILES)
  veer_fastddsgen_idl("${idl}" VEER_FASTDDSGEN_SOURCES VEER_FASTDDSGEN_HEADERS)
endforeach()
veer_generate_type_support("${VEER_IDL_FILES}" VEER_SUPPORT_SOURCES VEER_SUPPORT_HEADERS
  VEER_GENERATED_TESTS)

# One target drives every generator, so that no generated file has its rule
# in two targets that could build in parallel.
add_custom_target(veer_interfaces_codegen DEPENDS
  ${VEER_FASTDDSGEN_SOURCES} ${VEER_FASTDDSGEN_HEADERS}
  ${VEER_SUPPORT_SOURCES} ${VEER_SUPPORT_HEADERS} ${VEER_GENERATED_TESTS})

file(GLOB VEER_LIBRARY_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
add_library(veer_interfaces SHARED
  ${VEER_LIBRARY_SOURCES}
  ${VEER_FASTDDSGEN_SOURCES} ${VEER_FASTDDSGEN_HEADERS}
  ${VEER_SUPPORT_SOURCES} ${VEER_SUPPORT_HEADERS})
add_library(veer_interfaces::veer_interfaces ALIAS veer_interfaces)
add_dependencies(veer_interfaces veer_interfaces_codegen)
target_include_directories(veer_interfaces
  PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${VEER_GENERATED_DIR}/include>
    $<INSTALL_INTERFACE:include>
  PRIVATE
    "${CMAKE_CURRENT_SOURCE_DIR}/src")
target_link_libraries(veer_interfaces PUBLIC fastrtps fastcdr yaml-cpp)
target_compile_options(veer_interfaces PRIVATE -Wall -Werror=return-type)
# The hand-written sources also build cleanly with -Wextra; fastddsgen's do not.
set_source_files_properties(${VEER_LIBRARY_SOURCES} PROPERTIES COMPILE_OPTIONS "-Wextra")
set_target_properties(veer_interfaces PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0)

# Installation: the library, every header, the CMake package, and the
# interface definitions under share/veer_interfaces/<pkg>/<msg|srv|action>/.
include(CMakePackageConfigHelpers)
install(TARGETS veer_interfaces EXPORT veer_interfacesTargets
  LIBRARY DESTINATION lib ARCHIVE DESTINATION lib RUNTIME DESTINATION bin
  INCLUDES DESTINATION include)
install(DIRECTORY include/ DESTINATION include)
install(DIRECTORY "${VEER_GENERATED_DIR}/include/" DESTINATION include
  FILES_MATCHING PATTERN "*.h" PATTERN "*.hpp")
install(EXPORT veer_interfacesTargets NAMESPACE veer_interfaces::
  DESTINATION share/veer_interfaces/cmake)
configure_file(cmake/veer_interfacesConfig.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/veer_interfacesConfig.cmake" @ONLY)
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/veer_interfacesConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES
  "${CMAKE_CURRENT_BINARY_DIR}/veer_interfacesConfig.cmake"
  "${CMAKE_CURRENT_BINARY_DIR}/veer_interfacesConfigVersion.cmake"
  DESTINATION share/veer_interfaces/cmake)
set(VEER_INTERFACE_PACKAGES "")
foreach(idl IN LISTS VEER_IDL_FILES)
  string(REGEX REPLACE "/.*$" "" package "${idl}")
  list(APPEND VEER_INTERFACE_PACKAGES "${package}")
endforeach()
list(REMOVE_DUPLICATES VEER_INTERFACE_PACKAGES)
foreach(package IN LISTS VEER_INTERFACE_PACKAGES)
  install(DIRECTORY "${package}" DESTINATION share/veer_interfaces
    FILES_MATCHING PATTERN "*.idl" PATTERN "*.msg" PATTERN "*.srv" PATTERN "*.action")
endforeach()
install(FILES package.xml DESTINATION share/veer_interfaces)

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(GLOB VEER_INTERFACES_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test/*_test.cpp")
  add_executable(veer_interfaces_tests ${VEER_INTERFACES_TESTS} ${VEER_GENERATED_TESTS})
  add_dependencies(veer_interfaces_tests veer_interfaces_codegen)
  target_include_directories(veer_interfaces_tests PRIVATE
    "${CMAKE_CURRENT_SOURCE_DIR}/test" "${CMAKE_CURRENT_SOURCE_DIR}/src")
  target_link_libraries(veer_interfaces_tests PRIVATE veer_interfaces GTest::gtest GTest::gtest_main)
  target_compile_definitions(veer_interfaces_tests PRIVATE
    VEER_IDL_PYTHON="${VEER_IDL_PYTHON}"
    VEER_INTERFACES_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    VEER_INTERFACES_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/test_tmp")
  gtest_discover_tests(veer_interfaces_tests DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 120)
endif()
