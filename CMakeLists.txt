cmake_minimum_required(VERSION 3.25)
project(raytrace VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(RT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RT_PREVIEW "Build the --preview window where GLFW is installed" ON)
option(RT_FUZZ "Build only the libFuzzer target scene-fuzz (with clang: the fuzz preset)" OFF)
option(RT_FUZZ_TEST "Build scene-fuzz with clang as a sub-build and run it briefly in the tests" ON)

# Designated initialisers leave padding and Vulkan's optional fields out on purpose.
add_compile_options(-Wall -Wextra -Wpedantic -Wno-missing-field-initializers)
# GCC 12 at -O3 warns falsely inside std::string's operator+ (GCC bug 105651).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()

# The tutorial's float arithmetic, operation by operation: no multiply-add fusion, so the CPU
# twin (host/cpu/) rounds exactly as the shader's `precise` operations do. Project-wide, not a
# usage requirement of one target: the twin's headers (traversal.h, sampling.h, trace.h) are
# compiled into whatever includes them (the GPU backend's objects, the tests, the bench, the
# fuzzer), and the same inline function built in two contraction modes in two objects leaves
# the linker to keep either. A target that forgot to link an INTERFACE target would bring that
# back silently, so every file of the project gets the flag, the fuzzer's sub-build included.
# It costs nothing on baseline x86-64 (no FMA to fuse) and keeps the `native` preset's bytes.
add_compile_options(-ffp-contract=off)

find_package(glm REQUIRED)
if(RT_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()

include(CTest)
find_package(Vulkan 1.3 REQUIRED COMPONENTS glslangValidator)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
# The preview window is optional: without GLFW, --preview says it is not built in.
if(RT_PREVIEW)
  find_package(glfw3 3.3 QUIET)
  if(NOT glfw3_FOUND)
    message(STATUS "GLFW not found: raytrace is built without --preview (install libglfw3-dev)")
    set(RT_PREVIEW OFF)
  endif()
endif()

if(RT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# ---- shaders: GLSL -> SPIR-V -> a C array, at build time ----------------------------------
# rt_add_kernel(NAME SOURCE [DEFINES...]) makes ${NAME}.spv.h holding `const uint32_t NAME[]`.
set(RT_SHADER_DIR ${CMAKE_CURRENT_SOURCE_DIR}/shaders)
set(RT_GENERATED_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${RT_GENERATED_DIR})
set(RT_KERNEL_HEADERS)
function(rt_add_kernel name source)
  set(header ${RT_GENERATED_DIR}/${name}.spv.h)
  set(depfile ${RT_GENERATED_DIR}/${name}.d)
  list(TRANSFORM ARGN PREPEND "-D" OUTPUT_VARIABLE defines)
  add_custom_command(
    OUTPUT ${header}
    COMMAND Vulkan::glslangValidator --target-env vulkan1.1 --quiet -I${RT_SHADER_DIR}
            ${defines} --vn ${name} --depfile ${depfile} -o ${header} ${RT_SHADER_DIR}/${source}
    DEPENDS ${RT_SHADER_DIR}/${source}
    DEPFILE ${depfile}
    COMMENT "glslangValidator ${source} -> ${name}"
    VERBATIM)
  set(RT_KERNEL_HEADERS ${RT_KERNEL_HEADERS} ${header} PARENT_SCOPE)
endfunction()

# A method's six builds of the kernel (host/vulkan/shaders.cpp picks one): one sample an
# invocation, added to a sum; with its sample loop (RT_SAMPLE_LOOP); a 1-spp render's, one
# sample of a tile straight to its pixels (RT_ONE_SAMPLE): a pipeline then holds the method's
# code once, and no mode's code it never runs. Each with the tree's walks and without them
# (RT_WITHOUT_TREE), for scenes that have no tree (shaders/traversal.glsl).
function(rt_add_method_kernels method)
  foreach(build "" Loop Single)
    set(defines ${ARGN})
    if(build STREQUAL "Loop")
      list(APPEND defines RT_SAMPLE_LOOP)
    elseif(build STREQUAL "Single")
      list(APPEND defines RT_ONE_SAMPLE)
    endif()
    rt_add_kernel(trace${method}${build}Spv trace.comp ${defines})
    rt_add_kernel(trace${method}${build}NoTreeSpv trace.comp ${defines} RT_WITHOUT_TREE)
  endforeach()
  set(RT_KERNEL_HEADERS ${RT_KERNEL_HEADERS} PARENT_SCOPE)
endfunction()

rt_add_method_kernels(Seed RT_METHOD_SEED)
rt_add_method_kernels(Robust RT_METHOD_REFERENCE)
rt_add_method_kernels(RobustExact RT_METHOD_REFERENCE RT_PRIMARY_IN_DOUBLE)
rt_add_method_kernels(Double RT_METHOD_REFERENCE RT_FLOAT64)
rt_add_kernel(probeLoopLimitSpv probe_loop_limit.comp)

# ---- the library: everything but main(), shared by the CLI, tests and benchmark ----------
add_library(raytracer STATIC
  host/base/heap_pages.cpp
  host/render/backend.cpp
  host/render/band_render.cpp
  host/render/method.cpp
  host/render/method_report.cpp
  host/render/supersampling.cpp
  host/render/render_memory.cpp
  host/render/prepared_scene.cpp
  host/scene/parse.cpp
  host/scene/scene_file.cpp
  host/scene/sections.cpp
  host/scene/prepare.cpp
  host/scene/settle_bound.cpp
  host/scene/acceleration.cpp
  host/accel/bvh.cpp
  host/accel/light_cells.cpp
  host/accel/node_grid.cpp
  host/accel/primary_cells.cpp
  host/scene/random_scene.cpp
  host/scene/scene_text.cpp
  host/image/atomic_file.cpp
  host/image/standard_output.cpp
  host/image/temporary_files.cpp
  host/image/tga.cpp
  host/image/png.cpp
  host/image/compare.cpp
  host/image/read_image.cpp
  host/image/write_image.cpp
  host/cpu/seed.cpp
  host/cpu/primary_hit.cpp
  host/cpu/reference.cpp
  host/cpu/trace_pixel.cpp
  host/cpu/cpu_backend.cpp
  host/cli/stats.cpp
  host/preview/file_watcher.cpp
  host/preview/keys.cpp
  host/preview/letterbox.cpp
  host/preview/preview_state.cpp
  host/preview/save_name.cpp)
target_include_directories(raytracer PUBLIC host shaders)
target_link_libraries(raytracer PUBLIC glm::glm Vulkan::Headers
                      PRIVATE PkgConfig::STB nlohmann_json::nlohmann_json raytracer_vulkan)

# vulkan_raii.hpp is heavy: it stays inside host/vulkan/, behind a precompiled header; its
# objects become part of the raytracer library.
add_library(raytracer_vulkan OBJECT
  host/vulkan/validation.cpp
  host/vulkan/context.cpp
  host/vulkan/driver_select.cpp
  host/vulkan/buffer.cpp
  host/vulkan/device_errors.cpp
  host/vulkan/device_scene.cpp
  host/vulkan/dispatch_batch.cpp
  host/vulkan/timestamps.cpp
  host/vulkan/trace_pipeline.cpp
  host/vulkan/pipeline_cache.cpp
  host/vulkan/shaders.cpp
  host/vulkan/device_cache_file.cpp
  host/vulkan/device_quirks.cpp
  host/vulkan/fallback_policy.cpp
  host/vulkan/gpu_render_job.cpp
  host/vulkan/gpu_backend.cpp
  $<$<BOOL:${RT_PREVIEW}>:host/vulkan/swapchain.cpp host/vulkan/shown_image.cpp host/vulkan/presenter.cpp>
  ${RT_KERNEL_HEADERS})
# The SPIR-V is embedded here: rebuilt whenever a kernel is, whatever the compiler's dependency
# file recorded (ninja's log once lost this object's entry, and edited kernels stayed out of the
# binaries that were measured: docs/performance.md, section 9). The same for the variants below.
set_source_files_properties(host/vulkan/shaders.cpp PROPERTIES OBJECT_DEPENDS "${RT_KERNEL_HEADERS}")
target_include_directories(raytracer_vulkan PRIVATE host shaders ${RT_GENERATED_DIR})
target_compile_definitions(raytracer_vulkan PUBLIC VULKAN_HPP_NO_CONSTRUCTORS VULKAN_HPP_NO_SMART_HANDLE)
target_link_libraries(raytracer_vulkan PRIVATE Vulkan::Headers glm::glm)
target_precompile_headers(raytracer_vulkan PRIVATE host/vulkan/raii.h)

# raytrace_version.h for --version: the project's version and `git describe`, checked at every build.
add_custom_target(raytrace_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
          -DOUTPUT=${RT_GENERATED_DIR}/raytrace_version.h -P ${PROJECT_SOURCE_DIR}/cmake/version.cmake
  BYPRODUCTS ${RT_GENERATED_DIR}/raytrace_version.h
  COMMENT "the version raytrace is built as")
add_executable(raytrace host/cli/main.cpp host/cli/version.cpp)
add_dependencies(raytrace raytrace_version)
target_include_directories(raytrace PRIVATE ${RT_GENERATED_DIR})
target_link_libraries(raytrace PRIVATE raytracer CLI11::CLI11)
if(RT_PREVIEW)
  # The only code that sees GLFW; the headless paths never call it.
  target_sources(raytrace PRIVATE host/preview/window.cpp host/preview/preview.cpp)
  target_link_libraries(raytrace PRIVATE glfw)
else()
  target_sources(raytrace PRIVATE host/preview/preview_unavailable.cpp)
endif()

# Kernel variants for raytrace-kernel-variants: one loop, the data in different buffers.
foreach(variant storage uniform texel)
  string(SUBSTRING ${variant} 0 1 first)
  string(TOUPPER ${first} first)
  string(SUBSTRING ${variant} 1 -1 rest)
  rt_add_kernel(variant${first}${rest}Spv variants/${variant}.comp)
  rt_add_kernel(variant${first}${rest}SpecSpv variants/${variant}.comp SPEC_COUNT)
endforeach()
rt_add_kernel(variantStorageBroadcastSpv variants/storage_broadcast.comp)
add_executable(raytrace-kernel-variants bench/kernel_variants.cpp ${RT_KERNEL_HEADERS})
set_source_files_properties(bench/kernel_variants.cpp PROPERTIES OBJECT_DEPENDS "${RT_KERNEL_HEADERS}")
target_include_directories(raytrace-kernel-variants PRIVATE ${RT_GENERATED_DIR})
target_link_libraries(raytrace-kernel-variants PRIVATE raytracer CLI11::CLI11 Vulkan::Headers)
target_compile_definitions(raytrace-kernel-variants PRIVATE VULKAN_HPP_NO_CONSTRUCTORS VULKAN_HPP_NO_SMART_HANDLE)
target_precompile_headers(raytrace-kernel-variants PRIVATE host/vulkan/raii.h)

add_subdirectory(bench)

# Install rules (GNUInstallDirs), the man page, bash completion and the .deb (CPack).
include(cmake/install.cmake)

if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
