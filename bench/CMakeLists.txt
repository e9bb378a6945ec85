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

# Everything of raytrace-bench but its main(): the tests render through its peers too.
add_library(raytrace_bench_core STATIC
  fma_ceiling.cpp
  peers.cpp
  peers/tutorial_peer.cpp
  plan.cpp
  progress.cpp
  renderer.cpp
  results_csv.cpp
  runner.cpp
  summary.cpp)
add_dependencies(raytrace_bench_core bench_commit)
target_include_directories(raytrace_bench_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${RT_BENCH_GENERATED})
target_link_libraries(raytrace_bench_core PUBLIC raytracer)

add_executable(raytrace-bench main.cpp)
target_compile_definitions(raytrace-bench PRIVATE RT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(raytrace-bench PRIVATE raytrace_bench_core CLI11::CLI11)

# Embree, the CPU peer of issue 6, only where it is installed (libembree-dev): without it the
# bench runs the other peers and says that embree is not built. RT_HAVE_EMBREE is public: the
# tests compare its image with the tutorial's where it is built.
find_package(embree 3 QUIET)
find_package(TBB QUIET)
if(embree_FOUND AND TBB_FOUND)
  target_sources(raytrace_bench_core PRIVATE peers/embree_peer.cpp)
  target_compile_definitions(raytrace_bench_core PUBLIC RT_HAVE_EMBREE)
  target_link_libraries(raytrace_bench_core PRIVATE embree TBB::tbb)
  message(STATUS "raytrace-bench: with the embree peer (Embree ${embree_VERSION}, TBB ${TBB_VERSION})")
else()
  message(STATUS "raytrace-bench: no Embree 3 and TBB found, so no embree peer (apt install libembree-dev libtbb-dev)")
endif()
