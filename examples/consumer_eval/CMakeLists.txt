# A user's evaluation program built against an installed lineseg with its components:
#   cmake -S examples/consumer_eval -B build-eval -DCMAKE_PREFIX_PATH=PREFIX
cmake_minimum_required(VERSION 3.25)
project(lineseg_consumer_eval LANGUAGES CXX)
find_package(lineseg CONFIG REQUIRED COMPONENTS scenegen eval)
add_executable(consumer_eval main.cc)
target_link_libraries(consumer_eval PRIVATE lineseg::eval)
