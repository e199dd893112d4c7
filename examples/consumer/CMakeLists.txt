# A project of its own that uses the installed ttdyn package:
#   cmake --install build/release --prefix "$HOME/opt/ttdyn"
#   cmake -S examples/consumer -B /tmp/consumer -DCMAKE_PREFIX_PATH="$HOME/opt/ttdyn"
#   cmake --build /tmp/consumer && /tmp/consumer/one_car
cmake_minimum_required(VERSION 3.25)
project(ttdyn_consumer LANGUAGES CXX)

find_package(ttdyn CONFIG REQUIRED)

add_executable(one_car one_car.cpp)
target_link_libraries(one_car PRIVATE ttdyn::harness)  # brings ttdyn::model and C++20
# The installed data root (cases, parameter sets, profiles), as the package found it.
target_compile_definitions(one_car PRIVATE TTDYN_DATA_DIR="${ttdyn_DATA_DIR}")
