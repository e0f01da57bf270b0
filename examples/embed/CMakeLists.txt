# A program outside skylit's tree that uses the installed package:
#   cmake -S examples/embed -B build-example -DCMAKE_PREFIX_PATH=<skylit's install prefix>
cmake_minimum_required(VERSION 3.25)
project(skylit_embed_example LANGUAGES CXX)
find_package(skylit 0.1 CONFIG REQUIRED)
add_executable(embed_example main.cpp)
target_link_libraries(embed_example PRIVATE skylit::skylit)
target_compile_definitions(embed_example PRIVATE SKYLIT_MODELS_DIR="${skylit_MODELS_DIR}")
