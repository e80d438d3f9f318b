# GLSL compiled to SPIR-V at build time and embedded as C arrays
# (glslangValidator --vn), so the binary runs from any directory.
set(SHADER_SOURCES)
file(GLOB SHADER_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.vert ${CMAKE_CURRENT_SOURCE_DIR}/*.frag)
# Shared snippets pulled in with #include (GL_GOOGLE_include_directive).
file(GLOB SHADER_INCLUDES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.glsl)
set(SHADER_OUT ${CMAKE_CURRENT_BINARY_DIR}/include/shaders)
set(SHADER_HEADERS)
foreach(src ${SHADER_SOURCES})
  get_filename_component(name ${src} NAME)
  string(REPLACE "." "_" var ${name})
  set(out ${SHADER_OUT}/${var}.h)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${SHADER_OUT}
    COMMAND ${GLSLANG_VALIDATOR} --quiet -V --target-env vulkan1.3 --vn spirv_${var} -o ${out} ${src}
    DEPENDS ${src} ${SHADER_INCLUDES}
    COMMENT "glslangValidator ${name}"
    VERBATIM)
  list(APPEND SHADER_HEADERS ${out})
endforeach()
add_custom_target(shader_headers DEPENDS ${SHADER_HEADERS})
add_library(shaders INTERFACE)
add_dependencies(shaders shader_headers)
target_include_directories(shaders INTERFACE ${CMAKE_CURRENT_BINARY_DIR}/include)
