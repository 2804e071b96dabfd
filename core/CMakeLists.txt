# core: no Vulkan, no window. One static library per folder, in one order; each links only the
# libraries below it (docs/ARCHITECTURE.md), and tests/architecture checks every include:
#   util -> nurbs -> mesh -> model -> io -> anim, edit        detect -> util (the only OpenCV user)
add_subdirectory(util)
add_subdirectory(nurbs)
add_subdirectory(mesh)
add_subdirectory(model)
add_subdirectory(io)
add_subdirectory(anim)
add_subdirectory(edit)
add_subdirectory(detect)
