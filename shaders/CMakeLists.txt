# GLSL compiled to SPIR-V in the build tree with glslangValidator, include dependencies tracked
# through depfiles.
#   mimicface_add_shader(TARGET target SOURCE file.comp [OUTPUT name.spv] [DEFINES A B=1])
# adds to `target` (created on first use) a rule building ${CMAKE_CURRENT_BINARY_DIR}/<OUTPUT>.
function(mimicface_add_shader)
  cmake_parse_arguments(ARG "" "TARGET;SOURCE;OUTPUT" "DEFINES" ${ARGN})
  if(NOT ARG_OUTPUT)
    set(ARG_OUTPUT ${ARG_SOURCE}.spv)
  endif()
  set(input ${CMAKE_CURRENT_SOURCE_DIR}/${ARG_SOURCE})
  set(output ${CMAKE_CURRENT_BINARY_DIR}/${ARG_OUTPUT})
  list(TRANSFORM ARG_DEFINES PREPEND -D)
  add_custom_command(
    OUTPUT ${output}
    COMMAND Vulkan::glslangValidator --quiet --target-env vulkan1.2 -I${PROJECT_SOURCE_DIR} ${ARG_DEFINES}
            --depfile ${output}.d -o ${output} ${input}
    DEPENDS ${input}
    DEPFILE ${output}.d
    COMMENT "GLSL ${ARG_OUTPUT}"
    VERBATIM)
  if(NOT TARGET ${ARG_TARGET})
    add_custom_target(${ARG_TARGET} ALL)
  endif()
  set_property(TARGET ${ARG_TARGET} APPEND PROPERTY SOURCES ${output})
  add_custom_target(${ARG_TARGET}_${ARG_OUTPUT} DEPENDS ${output})
  add_dependencies(${ARG_TARGET} ${ARG_TARGET}_${ARG_OUTPUT})
endfunction()

# Proves that core/nurbs/shared_basis.h, the one definition of the basis functions, compiles as
# GLSL in float and double, as the C++ evaluator compiles it.
mimicface_add_shader(TARGET mimicface_shaders SOURCE basis_check.comp)
mimicface_add_shader(TARGET mimicface_shaders SOURCE basis_check.comp OUTPUT basis_check_double.comp.spv DEFINES MF_CHECK_DOUBLE)
