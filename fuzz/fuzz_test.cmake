# Included by tests/CMakeLists.txt: builds scene-fuzz with clang in a sub-build of this build
# (the project builds with g++, and libFuzzer comes with clang) and runs it on a fixed number
# of inputs in the test suite, seeded with scenes/ and every text that parse_test.cpp parses.
# The long runs use the `fuzz` preset (README, docs/reliability.md).
find_program(RT_CLANGXX NAMES clang++ clang++-14)
set(probe ${CMAKE_CURRENT_BINARY_DIR}/fuzz_probe.cpp)
file(WRITE ${probe} "#include <cstddef>\n#include <cstdint>\n"
     "extern \"C\" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }\n")
if(RT_CLANGXX)
  execute_process(COMMAND ${RT_CLANGXX} -fsanitize=fuzzer,address,undefined ${probe} -o ${probe}.out
                  RESULT_VARIABLE probeResult OUTPUT_QUIET ERROR_QUIET)
endif()
if(NOT RT_CLANGXX OR NOT probeResult EQUAL 0)
  message(FATAL_ERROR "The tests run scene-fuzz, which needs clang with libFuzzer: install clang "
                      "and libclang-rt-14-dev (scripts/install-deps does), or configure with "
                      "-DRT_FUZZ_TEST=OFF to leave the fuzzer out of the tests.")
endif()

include(ExternalProject)
set(RT_FUZZ_BUILD ${CMAKE_BINARY_DIR}/fuzz)
ExternalProject_Add(scene_fuzz
  SOURCE_DIR ${PROJECT_SOURCE_DIR}
  BINARY_DIR ${RT_FUZZ_BUILD}
  CMAKE_ARGS -DCMAKE_CXX_COMPILER=${RT_CLANGXX} -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRT_FUZZ=ON
             -DCMAKE_COMPILE_WARNING_AS_ERROR=${CMAKE_COMPILE_WARNING_AS_ERROR}
  BUILD_ALWAYS ON  # the sub-build's own ninja decides what is out of date
  BUILD_BYPRODUCTS ${RT_FUZZ_BUILD}/fuzz/scene-fuzz
  INSTALL_COMMAND "")

set(corpus ${CMAKE_CURRENT_BINARY_DIR}/fuzz-corpus)
add_test(NAME SceneFuzz.seedCorpus
         COMMAND ${CMAKE_COMMAND} -DCORPUS=${corpus} -DSCENES=${PROJECT_SOURCE_DIR}/scenes
                 -DTESTS=$<TARGET_FILE:raytrace_tests> -P ${PROJECT_SOURCE_DIR}/fuzz/seed_corpus.cmake)
set_tests_properties(SceneFuzz.seedCorpus PROPERTIES FIXTURES_SETUP fuzzCorpus)
# A fixed count, not a time: as much fuzzing on every machine, however fast it is. The seed
# fixes where it starts, not its whole path: two runs on the same seed corpus reach different
# inputs after a few thousand (measured 2026-12-25, with -reload=0 and without ASLR too).
# About 10 s here; the inputs it finds go into the corpus folder, crashes beside it.
add_test(NAME SceneFuzz.shortRun
         COMMAND ${RT_FUZZ_BUILD}/fuzz/scene-fuzz -runs=30000 -seed=1 -max_len=4096
                 -dict=${PROJECT_SOURCE_DIR}/fuzz/scene.dict
                 -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/fuzz- ${corpus})
set_tests_properties(SceneFuzz.shortRun PROPERTIES FIXTURES_REQUIRED fuzzCorpus)
