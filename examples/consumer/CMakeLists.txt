# A project that uses an installed mrtt, as a user's would.
cmake_minimum_required(VERSION 3.25)
project(mrtt_consumer LANGUAGES CXX)
find_package(mrtt REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE mrtt::mrtt)
