cmake_minimum_required(VERSION 3.25)
project(MimicFace VERSION 0.1.0 DESCRIPTION "NURBS generic 3D face authoring" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MIMICFACE_WERROR "Treat compiler warnings as errors" OFF)
add_compile_options(-Wall -Wextra -Wpedantic)
if(MIMICFACE_WERROR)
  add_compile_options(-Werror)
endif()

find_package(glm REQUIRED)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Vulkan REQUIRED COMPONENTS glslangValidator)
find_package(Catch2 REQUIRED)

enable_testing()

# Layers, bottom up (docs/ARCHITECTURE.md): dependencies point downwards only.
add_subdirectory(core)
add_subdirectory(shaders)
add_subdirectory(engine)
add_subdirectory(ui)
add_subdirectory(tests)
