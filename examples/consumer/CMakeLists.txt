# A user's project built against an installed lineseg:
#   cmake -S examples/consumer -B build-consumer -DCMAKE_PREFIX_PATH=PREFIX
cmake_minimum_required(VERSION 3.25)
project(lineseg_consumer LANGUAGES CXX)
find_package(lineseg CONFIG REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS imgcodecs)  # cv::imread, for this program only
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE lineseg::segmenter opencv_imgcodecs)
