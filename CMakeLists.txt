cmake_minimum_required(VERSION 3.18)
project(hybridflume_core LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(Python 3.9 COMPONENTS Interpreter Development.Module REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
execute_process(
  COMMAND "${Python_EXECUTABLE}" -m nanobind --cmake_dir
  OUTPUT_STRIP_TRAILING_WHITESPACE OUTPUT_VARIABLE nanobind_ROOT)
find_package(nanobind CONFIG REQUIRED)

nanobind_add_module(_core NB_STATIC cpp/bindings.cpp cpp/sph/engine.cpp
                    cpp/waves2dv/model.cpp)
target_include_directories(_core PRIVATE cpp)
target_link_libraries(_core PRIVATE OpenMP::OpenMP_CXX)
# -O3 without -march=native: the wheel must run on any x86-64 (the pair loop has its own AVX2
# clone, chosen at run time: engine.cpp). No -ffast-math: the removal of
# non-finite particles relies on std::isfinite.
target_compile_options(_core PRIVATE -O3 -fno-math-errno -Wall -Wextra)

install(TARGETS _core LIBRARY DESTINATION hybridflume)
