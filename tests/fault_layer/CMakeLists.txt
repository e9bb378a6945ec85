# The fault-injection layer (docs/reliability.md): a Vulkan layer that fails the Nth call of a
# chosen function with a chosen VkResult, or counts the calls a run makes. Its manifest names
# the library by its absolute path in this build, so VK_ADD_LAYER_PATH=<this build folder>
# finds it without installing anything.
add_library(VkLayer_rt_fault_injection SHARED fault_layer.cpp fault_config.cpp)
target_include_directories(VkLayer_rt_fault_injection PRIVATE ${Vulkan_INCLUDE_DIRS})
set_target_properties(VkLayer_rt_fault_injection PROPERTIES
  CXX_VISIBILITY_PRESET hidden
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set(RT_FAULT_LAYER_DIR ${CMAKE_CURRENT_BINARY_DIR}/manifest PARENT_SCOPE)
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/manifest/VkLayer_rt_fault_injection.json
  CONTENT [[{
  "file_format_version": "1.2.0",
  "layer": {
    "name": "VK_LAYER_RT_fault_injection",
    "type": "GLOBAL",
    "library_path": "$<TARGET_FILE:VkLayer_rt_fault_injection>",
    "api_version": "1.3.239",
    "implementation_version": "1",
    "description": "raytrace's tests: fails the Nth call of a Vulkan function (RT_FAULT), counts calls (RT_FAULT_COUNT)"
  }
}
]])
