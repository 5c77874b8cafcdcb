# Perception speed and accuracy (docs/benchmarks.md, "Perception"). The synthetic scenes come
# from the test tree (tests/perception/scenes.hpp), so benchmarks and tests share one truth.
add_executable(perception_bench perception_bench.cpp split_merge.cpp)
target_include_directories(perception_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/perception)
target_link_libraries(perception_bench PRIVATE bi::perception benchmark::benchmark bi_warnings)

if(BI_BENCH_PEERS)
  find_package(OpenCV REQUIRED COMPONENTS core imgproc)
  find_package(PCL REQUIRED COMPONENTS common sample_consensus segmentation filters)
  # The peers' own headers are not held to our warning flags.
  add_library(bi_perception_peers STATIC peer_opencv.cpp peer_pcl.cpp)
  target_include_directories(bi_perception_peers SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS} ${PCL_INCLUDE_DIRS})
  target_include_directories(bi_perception_peers PRIVATE ${PROJECT_SOURCE_DIR}/tests/perception)
  target_compile_definitions(bi_perception_peers PRIVATE ${PCL_DEFINITIONS})
  target_link_libraries(bi_perception_peers PUBLIC bi::perception ${OpenCV_LIBS} ${PCL_LIBRARIES})
  target_link_libraries(perception_bench PRIVATE bi_perception_peers)
  target_compile_definitions(perception_bench PRIVATE BI_HAVE_PEERS)
endif()
