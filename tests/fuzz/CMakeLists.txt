# libFuzzer targets (configure with CXX=clang++ -DSSQ_FUZZ=ON); scripts/fuzz runs them.
file(GLOB SSQ_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(src ${SSQ_FUZZ_SOURCES})
  get_filename_component(target ${src} NAME_WE)
  add_executable(${target} ${src})
  target_link_libraries(${target} PRIVATE ssq)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
