add_library(ssq_cli STATIC common/cli.cpp common/finishing_options.cpp)
target_link_libraries(ssq_cli PUBLIC ssq CLI11::CLI11)
target_include_directories(ssq_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)

# One executable per tools/ssq-<name>.cpp.
file(GLOB SSQ_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ssq-*.cpp)
set(SSQ_TOOLS "")
foreach(src ${SSQ_TOOL_SOURCES})
  get_filename_component(tool ${src} NAME_WE)
  add_executable(${tool} ${src})
  target_link_libraries(${tool} PRIVATE ssq_cli)
  if(SSQ_SANITIZE)
    # A tool only parses options and calls the library: unoptimized it runs
    # as fast, and compiles in half the time under the sanitizers.
    target_compile_options(${tool} PRIVATE -O0)
  endif()
  list(APPEND SSQ_TOOLS ${tool})
endforeach()
set(SSQ_TOOLS ${SSQ_TOOLS} PARENT_SCOPE)
install(TARGETS ${SSQ_TOOLS} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
