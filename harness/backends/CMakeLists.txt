# Mesa (libOSMesa, libEGL) is opened at run time (dynamic_library.h), not linked, so the program
# starts and the reference runs on a machine without it.
glc_folder_library(glc_backends LINK glc_reference glc_image glm::glm ${CMAKE_DL_LIBS})

# The built-in GLSL programs of harness/shaders/, compiled into the library.
set(shader_dir ${PROJECT_SOURCE_DIR}/harness/shaders)
file(GLOB shader_files CONFIGURE_DEPENDS ${shader_dir}/*.glsl ${shader_dir}/*.vert
  ${shader_dir}/*.frag)
set(shader_table ${CMAKE_CURRENT_BINARY_DIR}/builtin_shader_files.cpp)
add_custom_command(OUTPUT ${shader_table}
  COMMAND ${CMAKE_COMMAND} -DSHADER_DIR=${shader_dir} -DOUTPUT=${shader_table}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  DEPENDS ${shader_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  COMMENT "Embedding harness/shaders")
target_sources(glc_backends PRIVATE ${shader_table})
