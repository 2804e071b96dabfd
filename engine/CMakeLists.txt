# engine: Vulkan. Device and resources, GPU evaluators, renderers, and the scene every front end draws through.
add_library(mimicface_engine STATIC
  buffer.cpp
  camera.cpp
  compute_evaluator.cpp
  compute_grid.cpp
  context.cpp
  device_selection.cpp
  face_surfaces.cpp
  frame_pacer.cpp
  frame_uniforms.cpp
  gpu_model.cpp
  patch_seams.cpp
  image.cpp
  line_renderer.cpp
  mesh_renderer.cpp
  pipeline_builder.cpp
  memory.cpp
  morph_blender.cpp
  offscreen_target.cpp
  render_target.cpp
  scene.cpp
  surface_renderer.cpp
  swapchain.cpp
  vk/check.cpp
)
target_include_directories(mimicface_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mimicface_engine PUBLIC mimicface_model Vulkan::Vulkan PRIVATE mimicface_shaders)
# Vulkan structures are initialised as `VkXxxInfo info{VK_STRUCTURE_TYPE_XXX};`, the rest zeroed
# by aggregate initialisation, which -Wextra would flag field by field.
target_compile_options(mimicface_engine PUBLIC -Wno-missing-field-initializers)
