# GLSL compiled to SPIR-V in the build tree with glslangValidator (no SPIR-V in git), include
# dependencies tracked through depfiles, and embedded in the program as C arrays, so that the
# executable finds its shaders wherever it is installed.
#   mimicface_add_shader(SOURCE file.comp [NAME name] [DEFINES A B=1])
# builds ${MIMICFACE_SHADER_DIR}/<name>.h holding `const uint32_t <name>[]` (name defaults to the
# source's file name with '.' replaced by '_', e.g. evaluate_grid_comp), and adds it to the
# mimicface_shaders target. Link mimicface_shaders to include "shaders/<name>.h".
set(MIMICFACE_SHADER_DIR ${CMAKE_CURRENT_BINARY_DIR}/include/shaders)
add_library(mimicface_shaders INTERFACE)
target_include_directories(mimicface_shaders INTERFACE ${CMAKE_CURRENT_BINARY_DIR}/include)
add_custom_target(mimicface_shaders_spirv ALL)
add_dependencies(mimicface_shaders mimicface_shaders_spirv)

function(mimicface_add_shader)
  cmake_parse_arguments(ARG "" "SOURCE;NAME" "DEFINES" ${ARGN})
  if(NOT ARG_NAME)
    string(REPLACE "." "_" ARG_NAME ${ARG_SOURCE})
  endif()
  set(input ${CMAKE_CURRENT_SOURCE_DIR}/${ARG_SOURCE})
  set(output ${MIMICFACE_SHADER_DIR}/${ARG_NAME}.h)
  list(TRANSFORM ARG_DEFINES PREPEND -D)
  add_custom_command(
    OUTPUT ${output}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${MIMICFACE_SHADER_DIR}
    COMMAND Vulkan::glslangValidator --quiet --target-env vulkan1.1 -I${PROJECT_SOURCE_DIR} ${ARG_DEFINES}
            --depfile ${output}.d --vn ${ARG_NAME} -o ${output} ${input}
    DEPENDS ${input}
    DEPFILE ${output}.d
    COMMENT "GLSL ${ARG_SOURCE} -> ${ARG_NAME}"
    VERBATIM)
  add_custom_target(mimicface_shader_${ARG_NAME} DEPENDS ${output})
  add_dependencies(mimicface_shaders_spirv mimicface_shader_${ARG_NAME})
endfunction()

# core/nurbs/shared_basis.h, the one definition of the basis functions, compiled as GLSL in float
# and in double, as the C++ evaluator compiles it.
mimicface_add_shader(SOURCE basis_check.comp)
mimicface_add_shader(SOURCE basis_check.comp NAME basis_check_double_comp DEFINES MF_CHECK_DOUBLE)
# The compute evaluator: every surface on a parameter grid.
mimicface_add_shader(SOURCE tabulate_columns.comp)
# Morph targets blended into the control points before evaluation.
mimicface_add_shader(SOURCE morph_blend.comp)
mimicface_add_shader(SOURCE evaluate_grid.comp)
mimicface_add_shader(SOURCE seam_copy.comp)
# The tessellation renderer (and the evaluation stage with vertex capture for parity tests).
mimicface_add_shader(SOURCE surface.vert)
mimicface_add_shader(SOURCE surface.tesc)
mimicface_add_shader(SOURCE surface.tese)
mimicface_add_shader(SOURCE surface.tese NAME surface_capture_tese DEFINES MF_CAPTURE)
mimicface_add_shader(SOURCE surface.frag)
# Lines and points: curves, control nets, control points, axes.
mimicface_add_shader(SOURCE lines.vert)
mimicface_add_shader(SOURCE lines.frag)
# The compute path's indexed draw of the evaluated grids (fragment stage shared with surface.frag).
mimicface_add_shader(SOURCE mesh.vert)
