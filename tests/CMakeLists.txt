find_package(Catch2 2 REQUIRED)

# Unit tests: every tests/unit/<module>/test_*.cpp in one Catch2 executable.
file(GLOB_RECURSE SSQ_UNIT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*/test_*.cpp)
add_executable(ssq_unit_tests unit/main.cpp ${SSQ_UNIT_TEST_SOURCES})
target_link_libraries(ssq_unit_tests PRIVATE ssq Catch2::Catch2)
target_include_directories(ssq_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/unit ${CMAKE_CURRENT_SOURCE_DIR}/fuzz)
target_compile_definitions(ssq_unit_tests PRIVATE
  SSQ_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  SSQ_FUZZ_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus"
  SSQ_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
include(${Catch2_DIR}/Catch.cmake OPTIONAL RESULT_VARIABLE SSQ_CATCH_CMAKE)
if(SSQ_CATCH_CMAKE)
  catch_discover_tests(ssq_unit_tests TEST_PREFIX "unit: " PROPERTIES LABELS unit)
else()
  add_test(NAME unit COMMAND ssq_unit_tests)
endif()

# End-to-end tests: every tests/cli/*.sh (except lib.sh) against the built tools.
file(GLOB SSQ_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
list(FILTER SSQ_CLI_TESTS EXCLUDE REGEX "/lib\\.sh$")
foreach(script ${SSQ_CLI_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME "cli: ${name}" COMMAND bash ${script})
  set_tests_properties("cli: ${name}" PROPERTIES
    LABELS cli
    SKIP_RETURN_CODE 77
    ENVIRONMENT "SSQ_BIN=${PROJECT_BINARY_DIR}/tools;SSQ_SOURCE=${PROJECT_SOURCE_DIR};SSQ_SHARED=${PROJECT_SOURCE_DIR}/../shared"
    DEPENDS "")
endforeach()

# Man pages: each tool has one, it parses, and it mentions every long option --help lists.
foreach(tool ${SSQ_TOOLS})
  add_test(NAME "man: ${tool}" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check-man-page.sh
    $<TARGET_FILE:${tool}> ${PROJECT_SOURCE_DIR}/man/man1/${tool}.1)
  set_tests_properties("man: ${tool}" PROPERTIES LABELS man)
endforeach()
