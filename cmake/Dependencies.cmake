# Every dependency is a Debian package (see README); nothing is vendored.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.2 REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(PNG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ARPACK REQUIRED IMPORTED_TARGET arpack)

# SuiteSparse 5.x ships no CMake config: locate headers and libraries by hand.
find_path(SUITESPARSE_INCLUDE_DIR umfpack.h PATH_SUFFIXES suitesparse REQUIRED)
set(SSQ_SUITESPARSE_LIBS "")
foreach(lib umfpack cholmod amd colamd camd ccolamd suitesparseconfig)
  find_library(SUITESPARSE_${lib}_LIBRARY ${lib} REQUIRED)
  list(APPEND SSQ_SUITESPARSE_LIBS ${SUITESPARSE_${lib}_LIBRARY})
endforeach()
add_library(ssq_suitesparse INTERFACE)
target_include_directories(ssq_suitesparse INTERFACE ${SUITESPARSE_INCLUDE_DIR})
target_link_libraries(ssq_suitesparse INTERFACE ${SSQ_SUITESPARSE_LIBS})
