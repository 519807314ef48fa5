# The core library: one folder per idea under ssq/, every .cpp in it is part of libssq.
file(GLOB_RECURSE SSQ_LIB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ssq/*.cpp)
if(SSQ_FUZZ)
  # The fuzz targets read files and build complexes: the stages after those
  # are left out, which halves the instrumented build.
  list(FILTER SSQ_LIB_SOURCES INCLUDE REGEX "/ssq/(complex|io|mesh|morse|util)/")
endif()

# JSON Schemas are compiled in so that every reader validates without depending
# on where (or whether) the suite is installed.
file(GLOB SSQ_SCHEMA_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/schemas/*.schema.json)
set(SSQ_EMBEDDED_SCHEMAS ${CMAKE_CURRENT_BINARY_DIR}/embedded_schemas.cpp)
add_custom_command(
  OUTPUT ${SSQ_EMBEDDED_SCHEMAS}
  COMMAND ${CMAKE_COMMAND} -DOUT=${SSQ_EMBEDDED_SCHEMAS} -DSCHEMA_DIR=${PROJECT_SOURCE_DIR}/schemas
          -P ${PROJECT_SOURCE_DIR}/cmake/EmbedSchemas.cmake
  DEPENDS ${SSQ_SCHEMA_FILES} ${PROJECT_SOURCE_DIR}/cmake/EmbedSchemas.cmake
  COMMENT "Embedding JSON schemas")

add_library(ssq STATIC ${SSQ_LIB_SOURCES} ${SSQ_EMBEDDED_SCHEMAS})
target_include_directories(ssq PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(ssq PUBLIC SSQ_VERSION="${PROJECT_VERSION}")
target_compile_options(ssq PRIVATE -Wall -Wextra)
target_link_libraries(ssq
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE tinyobjloader::tinyobjloader_double PkgConfig::ARPACK ssq_suitesparse PNG::PNG)
