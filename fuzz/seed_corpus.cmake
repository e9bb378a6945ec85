# cmake -DCORPUS=dir -DSCENES=scenes -DTESTS=raytrace_tests -P seed_corpus.cmake
# Makes scene-fuzz's seed corpus afresh: every scene in scenes/ and every text that the parser
# tests parse (raytrace_tests writes them where RT_FUZZ_CORPUS points).
file(REMOVE_RECURSE ${CORPUS})
file(MAKE_DIRECTORY ${CORPUS})
file(GLOB_RECURSE scenes ${SCENES}/*.txt)  # scenes/stress/ too
file(COPY ${scenes} DESTINATION ${CORPUS})
execute_process(COMMAND ${CMAKE_COMMAND} -E env RT_FUZZ_CORPUS=${CORPUS} ${TESTS}
                        --gtest_filter=ParseScene.*
                RESULT_VARIABLE result OUTPUT_QUIET)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "${TESTS} --gtest_filter=ParseScene.* failed")
endif()
file(GLOB inputs ${CORPUS}/*)
list(LENGTH inputs count)
message(STATUS "${count} seed inputs in ${CORPUS}")
if(count LESS 100)  # parse_test.cpp parses some 200 texts: fewer means the recording broke
  message(FATAL_ERROR "only ${count} seed inputs")
endif()
