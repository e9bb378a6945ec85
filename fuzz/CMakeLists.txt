# scene-fuzz: libFuzzer on the scene parser, its validation and the CPU tracer behind it, with
# AddressSanitizer and UndefinedBehaviorSanitizer. Needs clang (the `fuzz` preset, or the
# sub-build that the default build makes for its short run in the test suite).
add_executable(scene-fuzz
  scene_fuzz.cpp
  ${PROJECT_SOURCE_DIR}/host/scene/parse.cpp
  ${PROJECT_SOURCE_DIR}/host/scene/scene_file.cpp
  ${PROJECT_SOURCE_DIR}/host/scene/sections.cpp
  ${PROJECT_SOURCE_DIR}/host/scene/scene_text.cpp
  ${PROJECT_SOURCE_DIR}/host/scene/prepare.cpp
  ${PROJECT_SOURCE_DIR}/host/scene/acceleration.cpp
  ${PROJECT_SOURCE_DIR}/host/accel/bvh.cpp
  ${PROJECT_SOURCE_DIR}/host/accel/light_cells.cpp
  ${PROJECT_SOURCE_DIR}/host/accel/node_grid.cpp
  ${PROJECT_SOURCE_DIR}/host/accel/primary_cells.cpp
  ${PROJECT_SOURCE_DIR}/host/cpu/seed.cpp)
target_include_directories(scene-fuzz PRIVATE ${PROJECT_SOURCE_DIR}/host ${PROJECT_SOURCE_DIR}/shaders)
target_link_libraries(scene-fuzz PRIVATE glm::glm)
# Every finding stops the run: UBSan aborts instead of printing and going on.
set(RT_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
# -ffp-contract=off comes from the top-level CMakeLists.txt, as for every target.
target_compile_options(scene-fuzz PRIVATE ${RT_FUZZ_FLAGS})
target_link_options(scene-fuzz PRIVATE ${RT_FUZZ_FLAGS})
