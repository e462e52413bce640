# The examples, each an outside project of its own (configure one alone the same way), built here
# in one go against an installed panelsim: cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=P
cmake_minimum_required(VERSION 3.22)
project(panelsim_examples LANGUAGES CXX)
add_subdirectory(run_valve)
add_subdirectory(check_trajectory)
add_subdirectory(own_controller)
add_subdirectory(run_study)
