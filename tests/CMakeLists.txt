find_package(GTest REQUIRED)
include(GoogleTest)

add_subdirectory(fault_layer)

add_executable(raytrace_tests
  support.cpp
  accuracy_test.cpp
  acceleration_test.cpp
  atomic_file_test.cpp
  band_render_test.cpp
  bvh_test.cpp
  xvfb.cpp
  bench_test.cpp
  cli_test.cpp
  covered_run_test.cpp
  cli_bands_test.cpp
  cli_faults_test.cpp
  device_quirks_test.cpp
  driver_select_test.cpp
  fault_injection_test.cpp
  file_watcher_test.cpp
  heap_pages_test.cpp
  install_test.cpp
  keys_test.cpp
  letterbox_test.cpp
  light_cells_test.cpp
  node_grid_test.cpp
  merge_rounds_test.cpp
  parity_test.cpp
  parse_test.cpp
  pixel_run_test.cpp
  plot_test.cpp
  prepare_test.cpp
  primary_cells_test.cpp
  primary_hit_test.cpp
  ray_count_test.cpp
  preview_state_test.cpp
  preview_test.cpp
  reference_test.cpp
  render_memory_test.cpp
  sampling_test.cpp
  settle_bound_test.cpp
  save_name_test.cpp
  scene_file_test.cpp
  seed_test.cpp
  standard_output_test.cpp
  tga_test.cpp
  validation_test.cpp
  version_test.cpp
  pixel_list_order_test.cpp
  tile_list_test.cpp
  workgroup_order_test.cpp)
target_link_libraries(raytrace_tests PRIVATE raytracer raytrace_bench_core GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(raytrace_tests PRIVATE
  RT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RT_RAYTRACE_EXE="$<TARGET_FILE:raytrace>"
  RT_HAS_PREVIEW=$<BOOL:${RT_PREVIEW}>
  RT_BENCH_EXE="$<TARGET_FILE:raytrace-bench>"
  RT_FAULT_LAYER_DIR="${RT_FAULT_LAYER_DIR}"
  RT_PROJECT_VERSION="${PROJECT_VERSION}"
  RT_BUILD_DIR="${PROJECT_BINARY_DIR}"
  RT_CMAKE_COMMAND="${CMAKE_COMMAND}"
  RT_CPACK_COMMAND="${CMAKE_CPACK_COMMAND}"
  RT_HAS_MAN_PAGE=$<TARGET_EXISTS:raytrace_man_page>)
# install_test.cpp installs what the build made: all of it must be there.
add_dependencies(raytrace_tests raytrace raytrace-bench raytrace-accuracy VkLayer_rt_fault_injection)
if(TARGET raytrace_man_page)
  add_dependencies(raytrace_tests raytrace_man_page)
endif()

# Every test runs on real lavapipe, whatever else is installed.
set(RT_TEST_ENVIRONMENT
  VK_DRIVER_FILES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json)
gtest_discover_tests(raytrace_tests
  TEST_FILTER "-*FaultInjection*"
  PROPERTIES ENVIRONMENT "${RT_TEST_ENVIRONMENT}"
  DISCOVERY_TIMEOUT 30)
# The sweep of injected device faults (fault_injection_test.cpp): a few hundred short runs of
# raytrace, labelled so that they can be run alone (ctest -L fault_injection); the presets
# run them with everything else.
gtest_discover_tests(raytrace_tests
  TEST_FILTER "*FaultInjection*"
  PROPERTIES ENVIRONMENT "${RT_TEST_ENVIRONMENT}" LABELS fault_injection
  DISCOVERY_TIMEOUT 30)

if(RT_FUZZ_TEST)
  include(${PROJECT_SOURCE_DIR}/fuzz/fuzz_test.cmake)
endif()
