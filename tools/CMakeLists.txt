# tools: the geometry. No Vulkan, no UI, never includes engine/ or app/.
# One algorithm per source file; the glob keeps parallel work from colliding here.
# CGAL (exact 2D triangulation for cut caps) stays private: its headers appear
# only in .cpp files, so nothing above tools pays its compile time.
find_package(CGAL REQUIRED)
find_package(OpenSSL REQUIRED)  # SHA-256 content hashes (libcrypto only)
file(GLOB TOOLS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(tools ${TOOLS_SOURCES})
target_include_directories(tools PUBLIC include)
target_link_libraries(tools PUBLIC glm::glm PRIVATE assimp::assimp CGAL::CGAL OpenSSL::Crypto)
archcollage_warnings(tools)

if(ARCHCOLLAGE_SANITIZE)
  # CGAL's arrangement iterators static_cast a face to a derived face type it
  # was not created as (CGAL/Arrangement_2/Arrangement_2_iterators.h), which
  # UBSan's dynamic-type (vptr) check reports from inside the library. The
  # other checks stay on for this file.
  set_source_files_properties(src/polygon_overlap.cpp PROPERTIES COMPILE_OPTIONS "-fno-sanitize=vptr")
endif()
