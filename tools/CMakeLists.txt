# tools: the geometry. No Vulkan, no UI, never includes engine/ or app/.
# One algorithm per source file; the glob keeps parallel work from colliding here.
# CGAL (exact 2D triangulation for cut caps) stays private: its headers appear
# only in .cpp files, so nothing above tools pays its compile time.
find_package(CGAL REQUIRED)
# The collage's oriented bounding box needs CGAL's Eigen support; its k-NN
# index uses nanoflann (header only) and FAISS (static, with OpenMP and BLAS).
# OpenSSL's libcrypto gives the SHA-256 content hashes. All private, like CGAL.
find_package(Eigen3 3.1.0 REQUIRED)
include(CGAL_Eigen3_support)
find_package(OpenMP REQUIRED)
find_package(faiss REQUIRED)
find_package(OpenSSL REQUIRED)
file(GLOB TOOLS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(tools ${TOOLS_SOURCES})
target_include_directories(tools PUBLIC include)
target_link_libraries(tools PUBLIC glm::glm PRIVATE assimp::assimp CGAL::CGAL CGAL::Eigen3_support faiss OpenMP::OpenMP_CXX
                      OpenSSL::Crypto)
archcollage_warnings(tools)

if(ARCHCOLLAGE_SANITIZE)
  # CGAL's arrangement iterators static_cast a face to a derived face type it
  # was not created as (CGAL/Arrangement_2/Arrangement_2_iterators.h), which
  # UBSan's dynamic-type (vptr) check reports from inside the library. The
  # other checks stay on for this file.
  set_source_files_properties(src/polygon_overlap.cpp PROPERTIES COMPILE_OPTIONS "-fno-sanitize=vptr")
endif()

# The isolated import's worker (tools/isolated_import.hpp) as a small program
# of its own, started fresh for each import instead of forking the caller.
# Only what the import needs is linked (--as-needed drops the rest), so it
# starts in milliseconds. tools looks for it where it is built, then beside
# the running program, and forks when it is in neither place.
add_executable(archcollage-import-worker worker/import_worker_main.cpp)
target_link_libraries(archcollage-import-worker PRIVATE tools)
target_link_options(archcollage-import-worker PRIVATE -Wl,--as-needed)
archcollage_warnings(archcollage-import-worker)
target_compile_definitions(tools PRIVATE
  ARCHCOLLAGE_IMPORT_WORKER_BUILT="$<TARGET_FILE:archcollage-import-worker>")
