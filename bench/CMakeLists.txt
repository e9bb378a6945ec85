# The reports beside raytrace, on the same library: raytrace-accuracy (every method against the
# reference) and raytrace-bench (speed against accuracy).
add_executable(raytrace-accuracy raytrace_accuracy.cpp)
target_link_libraries(raytrace-accuracy PRIVATE raytracer CLI11::CLI11)

set(RT_BENCH_GENERATED ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_target(bench_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUTPUT=${RT_BENCH_GENERATED}/bench_commit.h -P ${CMAKE_CURRENT_SOURCE_DIR}/commit.cmake
  BYPRODUCTS ${RT_BENCH_GENERATED}/bench_commit.h
  COMMENT "the commit raytrace-bench is built from")

add_executable(raytrace-bench
  fma_ceiling.cpp
  main.cpp
  peers.cpp
  peers/tutorial_peer.cpp
  plan.cpp
  progress.cpp
  results_csv.cpp
  runner.cpp
  summary.cpp)
add_dependencies(raytrace-bench bench_commit)
target_include_directories(raytrace-bench PRIVATE ${RT_BENCH_GENERATED} ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(raytrace-bench PRIVATE RT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(raytrace-bench PRIVATE raytracer CLI11::CLI11)

# Embree, the CPU peer of issue 6, only where it is installed (libembree-dev): without it the
# bench runs the other peers and says that embree is not built.
find_package(embree 3 QUIET)
if(embree_FOUND)
  target_sources(raytrace-bench PRIVATE peers/embree_peer.cpp)
  target_compile_definitions(raytrace-bench PRIVATE RT_HAVE_EMBREE)
  target_link_libraries(raytrace-bench PRIVATE embree)
  message(STATUS "raytrace-bench: with the embree peer (Embree ${embree_VERSION})")
else()
  message(STATUS "raytrace-bench: no Embree 3 found, so no embree peer (apt install libembree-dev)")
endif()
