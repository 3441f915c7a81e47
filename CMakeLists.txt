cmake_minimum_required(VERSION 3.25)
project(Breach VERSION 0.1.0 LANGUAGES C CXX)  # C: FindHDF5 try-compiles a C file

# ---------------------------------------------------------------------------
# Options
# ---------------------------------------------------------------------------
set(BREACH_CUDA "AUTO" CACHE STRING "Build the CUDA backend: AUTO (when nvcc is found), ON, OFF")
set_property(CACHE BREACH_CUDA PROPERTY STRINGS AUTO ON OFF)
option(BREACH_TESTS "Build the GoogleTest suites" ON)
# run.cell_cull in CUDA kernels: off by default, its code costs the force pass registers
# (core/neighbours/cell_grid.h, kCellCullCompiled).
option(BREACH_CUDA_CELL_CULL "Compile cell culling (run.cell_cull) into the CUDA kernels" OFF)
# Fast division, square root and denormal flushing in CUDA kernels (nvcc -prec-div=false
# -prec-sqrt=false -ftz=true): the force pass's divisions and square roots become the
# hardware's approximations (at most 2 ulp, denormals flushed to zero), as DualSPHysics builds
# with -use_fast_math. Transcendentals (powf in the equation of state, expf, logf) stay the
# accurate ones. Alone, ON measured 0.830 against 1.021 ms per step for the DualSPHysics case
# at 107 k and 4.22 against 5.08 at 1 M (H100, one call; tests/benchmarks/README.md, session 19).
option(BREACH_CUDA_FAST_ARITHMETIC "Approximate division and sqrt, flushed denormals, in CUDA kernels" ON)
option(BREACH_BENCHMARKS "Build the Google Benchmark cases" ON)
option(BREACH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(BREACH_FUZZ "Build the libFuzzer target fuzz_scene_reader (clang only)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(BREACH_HAVE_CUDA OFF)
if(BREACH_CUDA STREQUAL "ON" OR BREACH_CUDA STREQUAL "AUTO")
  include(CheckLanguage)
  if(NOT CMAKE_CUDA_COMPILER AND EXISTS /usr/local/cuda/bin/nvcc)
    set(CMAKE_CUDA_COMPILER /usr/local/cuda/bin/nvcc)
  endif()
  check_language(CUDA)
  if(CMAKE_CUDA_COMPILER)
    if(NOT DEFINED CMAKE_CUDA_ARCHITECTURES)
      set(CMAKE_CUDA_ARCHITECTURES 90)
    endif()
    # CMake 3.25 does not know nvcc 13's C++20 dialect flag: pass -std=c++20 directly.
    enable_language(CUDA)
    set(BREACH_HAVE_CUDA ON)
  elseif(BREACH_CUDA STREQUAL "ON")
    message(FATAL_ERROR "BREACH_CUDA=ON but no CUDA compiler (nvcc) was found")
  endif()
endif()
set(BREACH_HAVE_CUDA ${BREACH_HAVE_CUDA} CACHE INTERNAL "CUDA backend built")
message(STATUS "Breach: CUDA backend ${BREACH_HAVE_CUDA}")

# ---------------------------------------------------------------------------
# Dependencies (all from Debian 12 packages; see README.md)
# ---------------------------------------------------------------------------
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
if(BREACH_TESTS)
  find_package(GTest REQUIRED)
endif()
if(BREACH_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
if(BREACH_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "BREACH_FUZZ=ON needs clang (libFuzzer is part of clang), not "
    "${CMAKE_CXX_COMPILER_ID}: configure a fresh build folder with "
    "-DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++")
endif()

# AddressSanitizer + UndefinedBehaviorSanitizer for the CPU build (tests/README.md has the
# commands). UBSan stops at the first report (no recovery) so that a test fails on it;
# float-cast-overflow (not in GCC's -fsanitize=undefined) is UB too and is added.
if(BREACH_SANITIZE)
  if(BREACH_HAVE_CUDA)
    message(FATAL_ERROR "BREACH_SANITIZE=ON is for the CPU build: configure with -DBREACH_CUDA=OFF")
  endif()
  set(BREACH_SANITIZE_FLAGS -fsanitize=address,undefined,float-cast-overflow
      -fno-sanitize-recover=all)
  # -O1 -g1 (line tables) after the build type's flags, which they override: reports keep
  # file:line, and the CGAL sources compile in half the time of -O2 -g under the sanitizers.
  add_compile_options(${BREACH_SANITIZE_FLAGS} -fno-omit-frame-pointer -O1 -g1)
  add_link_options(${BREACH_SANITIZE_FLAGS})
endif()

set(BREACH_WARNINGS -Wall -Wextra -Wno-unknown-pragmas)
# sqrtf and friends without errno: lets GCC inline them as single instructions (no NaN
# or rounding semantics change; Breach never reads errno).
add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-fno-math-errno>)

# ---------------------------------------------------------------------------
# Libraries, by floor (DESIGN.md "Floors")
# ---------------------------------------------------------------------------
# Host-only sources: every .cpp under the listed folders. CUDA sources (*.cu) join
# breach_core only when the CUDA backend is built.
file(GLOB_RECURSE BREACH_CORE_SOURCES CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/core/*.cpp
  ${PROJECT_SOURCE_DIR}/boundaries/*.cpp
  ${PROJECT_SOURCE_DIR}/rheology/*.cpp
  ${PROJECT_SOURCE_DIR}/validation/*.cpp)
# core/app/ is the top floor (the command line): it goes into the executable only.
list(FILTER BREACH_CORE_SOURCES EXCLUDE REGEX ".*/core/app/.*")

add_library(breach_core STATIC ${BREACH_CORE_SOURCES})
target_include_directories(breach_core PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(breach_core PRIVATE $<$<COMPILE_LANGUAGE:CXX>:${BREACH_WARNINGS}>)
target_compile_definitions(breach_core PUBLIC BREACH_VERSION="${PROJECT_VERSION}"
  BREACH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(breach_core PUBLIC
  Eigen3::Eigen CGAL::CGAL tomlplusplus::tomlplusplus fmt::fmt nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX
  ${HDF5_C_LIBRARIES})
target_include_directories(breach_core PUBLIC ${HDF5_C_INCLUDE_DIRS})

if(BREACH_HAVE_CUDA)
  file(GLOB_RECURSE BREACH_CUDA_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/core/*.cu)
  add_library(breach_cuda STATIC ${BREACH_CUDA_SOURCES})
  target_include_directories(breach_cuda PUBLIC ${PROJECT_SOURCE_DIR})
  target_compile_options(breach_cuda PRIVATE
    $<$<COMPILE_LANGUAGE:CUDA>:-std=c++20 --extended-lambda --expt-relaxed-constexpr -lineinfo>)
  set_target_properties(breach_cuda PROPERTIES CUDA_SEPARABLE_COMPILATION OFF CUDA_STANDARD_REQUIRED OFF)
  target_compile_definitions(breach_cuda PUBLIC BREACH_WITH_CUDA=1)
  if(BREACH_CUDA_CELL_CULL)
    target_compile_definitions(breach_cuda PUBLIC BREACH_CUDA_CELL_CULL=1)
  endif()
  if(BREACH_CUDA_FAST_ARITHMETIC)
    target_compile_options(breach_cuda PRIVATE
      $<$<COMPILE_LANGUAGE:CUDA>:-prec-div=false -prec-sqrt=false -ftz=true>)
  endif()
  target_link_libraries(breach_core PUBLIC breach_cuda)
endif()

file(GLOB BREACH_APP_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/core/app/*.cpp)
add_executable(breach ${BREACH_APP_SOURCES})
target_link_libraries(breach PRIVATE breach_core CLI11::CLI11)
target_compile_options(breach PRIVATE ${BREACH_WARNINGS})

# ---------------------------------------------------------------------------
# Tests and benchmarks
# ---------------------------------------------------------------------------
if(BREACH_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(BREACH_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
