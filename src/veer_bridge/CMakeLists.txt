cmake_minimum_required(VERSION 3.16)
project(veer_bridge VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
add_compile_options(-Wall -Wextra -Werror=return-type)

find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_package(veer_interfaces REQUIRED)
find_package(veer_runtime REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(websocketpp REQUIRED)
find_package(Threads REQUIRED)

# The text of every installed .msg and .srv, compiled in, for the channels' ros2msg schemas.
file(GLOB_RECURSE VEER_BRIDGE_INTERFACE_FILES CONFIGURE_DEPENDS
  ${veer_interfaces_INTERFACES_DIR}/*.msg ${veer_interfaces_INTERFACES_DIR}/*.srv)
set(VEER_BRIDGE_DEFINITIONS_CPP ${CMAKE_CURRENT_BINARY_DIR}/generated/interface_definitions.cpp)
add_custom_command(OUTPUT ${VEER_BRIDGE_DEFINITIONS_CPP}
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/generate_definitions.py
    --root ${veer_interfaces_INTERFACES_DIR} --out ${VEER_BRIDGE_DEFINITIONS_CPP}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmake/generate_definitions.py ${VEER_BRIDGE_INTERFACE_FILES}
  COMMENT "veer_bridge: interface definitions")

# The protocol, the core, the schemas, the socket server: no DDS (ParameterValue only).
file(GLOB VEER_BRIDGE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(veer_bridge SHARED ${VEER_BRIDGE_SOURCES} ${VEER_BRIDGE_DEFINITIONS_CPP})
target_include_directories(veer_bridge PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(veer_bridge PUBLIC veer_runtime::veer_runtime veer_interfaces::veer_interfaces
  nlohmann_json::nlohmann_json PRIVATE Threads::Threads)
set_target_properties(veer_bridge PROPERTIES INSTALL_RPATH_USE_LINK_PATH TRUE)
target_compile_definitions(veer_bridge PRIVATE ASIO_STANDALONE)

install(DIRECTORY include/ DESTINATION include)
install(TARGETS veer_bridge EXPORT veer_bridgeTargets
  LIBRARY DESTINATION lib ARCHIVE DESTINATION lib RUNTIME DESTINATION bin)
install(EXPORT veer_bridgeTargets NAMESPACE veer_bridge:: DESTINATION share/veer_bridge/cmake)
configure_file(cmake/veer_bridgeConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/veer_bridgeConfig.cmake @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/veer_bridgeConfig.cmake
  DESTINATION share/veer_bridge/cmake)

# The component: the DDS graph's topics as channels, subscriptions, client publishers,
# parameter services.
add_library(veer_bridge_components SHARED component/foxglove_bridge.cpp)
target_link_libraries(veer_bridge_components PRIVATE veer_bridge veer_runtime::veer_runtime
  Threads::Threads dl)
set_target_properties(veer_bridge_components PROPERTIES INSTALL_RPATH "$ORIGIN"
  INSTALL_RPATH_USE_LINK_PATH TRUE)
veer_register_component(veer_bridge_components "veer_bridge::FoxgloveBridge")
veer_install_component_index()
install(TARGETS veer_bridge_components LIBRARY DESTINATION lib)
# The folder the bridge serves over HTTP (share/veer_bridge/web; the built-in view below).
install(DIRECTORY DESTINATION share/veer_bridge/web)

# The npm packages of web/package-lock.json, installed with `npm ci` into the build tree.
find_program(VEER_NODE node)
find_program(VEER_NPM npm)
set(VEER_BRIDGE_NODE_MODULES ${CMAKE_CURRENT_BINARY_DIR}/web/node_modules)
if(VEER_NODE AND VEER_NPM)
  configure_file(web/package.json ${CMAKE_CURRENT_BINARY_DIR}/web/package.json COPYONLY)
  configure_file(web/package-lock.json ${CMAKE_CURRENT_BINARY_DIR}/web/package-lock.json COPYONLY)
  add_custom_command(OUTPUT ${VEER_BRIDGE_NODE_MODULES}/.package-lock.json
    COMMAND ${VEER_NPM} ci --no-audit --no-fund --loglevel=error
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/web
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/web/package-lock.json
    COMMENT "veer_bridge: npm ci (web/package-lock.json)")
  # The built-in view: web/src bundled with esbuild into the folder the bridge serves.
  file(GLOB VEER_BRIDGE_WEB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/web/src/*)
  set(VEER_BRIDGE_SITE ${CMAKE_CURRENT_BINARY_DIR}/web/site)
  add_custom_command(OUTPUT ${VEER_BRIDGE_SITE}/view.js ${VEER_BRIDGE_SITE}/index.html
      ${VEER_BRIDGE_SITE}/view.css
    COMMAND ${CMAKE_COMMAND} -E env NODE_PATH=${VEER_BRIDGE_NODE_MODULES} ${VEER_BRIDGE_NODE_MODULES}/.bin/esbuild
      ${CMAKE_CURRENT_SOURCE_DIR}/web/src/view.js --bundle --format=iife --platform=browser
      --target=es2020 --minify --log-level=warning --outfile=${VEER_BRIDGE_SITE}/view.js
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/web/src/index.html
      ${CMAKE_CURRENT_SOURCE_DIR}/web/src/view.css ${VEER_BRIDGE_SITE}/
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/web
    DEPENDS ${VEER_BRIDGE_WEB_SOURCES} ${VEER_BRIDGE_NODE_MODULES}/.package-lock.json
    COMMENT "veer_bridge: the built-in view (esbuild)")
  add_custom_target(veer_bridge_site ALL DEPENDS ${VEER_BRIDGE_SITE}/view.js)
  install(DIRECTORY ${VEER_BRIDGE_SITE}/ DESTINATION share/veer_bridge/web)
else()
  message(WARNING "veer_bridge: node or npm not found; no built-in view, the Node.js tests are skipped")
endif()

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(GLOB VEER_BRIDGE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/*_test.cpp)
  add_executable(veer_bridge_tests ${VEER_BRIDGE_TESTS})
  target_link_libraries(veer_bridge_tests PRIVATE veer_bridge veer_bridge_components
    veer_runtime::veer_runtime GTest::gtest GTest::gtest_main Threads::Threads)
  target_compile_definitions(veer_bridge_tests PRIVATE ASIO_STANDALONE)
  target_link_options(veer_bridge_tests PRIVATE "LINKER:--no-as-needed")
  gtest_discover_tests(veer_bridge_tests DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 120)

  # scripts/demo.sh, run as a user would (what is installed; no build).
  find_program(VEER_TEST_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
  add_test(NAME bridge_demo_script COMMAND ${VEER_TEST_PYTHON} -m unittest -v test_demo_script
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/test)
  set_tests_properties(bridge_demo_script PROPERTIES TIMEOUT 900 RESOURCE_LOCK veer_bridge_stack
    ENVIRONMENT "VEER_REPO_ROOT=${CMAKE_CURRENT_SOURCE_DIR}/../..")

  # Node.js tests against a running stack (node's test runner), one ctest each.
  # view_page drives Debian's chromium with puppeteer-core.
  file(GLOB VEER_BRIDGE_NODE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/web/test/*.test.js)
  foreach(test_file ${VEER_BRIDGE_NODE_TESTS})
    get_filename_component(test_name ${test_file} NAME_WE)
    if(VEER_NODE AND VEER_NPM)
      add_test(NAME bridge_${test_name} COMMAND ${VEER_NODE} --test ${test_file})
    else()
      add_test(NAME bridge_${test_name}
        COMMAND sh -c "echo 'skipped: node or npm was not found when veer_bridge was configured'; exit 77")
    endif()
    set_tests_properties(bridge_${test_name} PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77
      RESOURCE_LOCK veer_bridge_stack
      ENVIRONMENT "NODE_PATH=${VEER_BRIDGE_NODE_MODULES};VEER_REPO_ROOT=${CMAKE_CURRENT_SOURCE_DIR}/../..;VEER_TEST_OUTPUT=${CMAKE_CURRENT_BINARY_DIR}/test_output")
  endforeach()
endif()
