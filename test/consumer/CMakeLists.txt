# A user project: finds the installed emusim package and links the umbrella target.
cmake_minimum_required(VERSION 3.16)
project(emusim_consumer LANGUAGES CXX)
find_package(emusim 0.1 REQUIRED)
add_executable(emusim_consumer main.cpp)
target_link_libraries(emusim_consumer PRIVATE emusim::emusim)
