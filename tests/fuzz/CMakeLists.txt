# libFuzzer target on the scene reader (BREACH_FUZZ=ON, clang only; tests/README.md).
# Built from the reader's own sources so that the reader, toml++ (header-only here:
# toml_config.h) and fmt are all instrumented; the rest of Breach is not needed.
include(CheckCXXSourceCompiles)
set(BREACH_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
    -fno-omit-frame-pointer)
# Two known bugs in toml++ headers, each ignored for one function and one check (the
# file says why).
set(BREACH_FUZZ_IGNORE -fsanitize-ignorelist=${CMAKE_CURRENT_SOURCE_DIR}/toml_ignorelist.txt)
set(CMAKE_REQUIRED_FLAGS "-fsanitize=fuzzer")
set(CMAKE_REQUIRED_LINK_OPTIONS "-fsanitize=fuzzer")
check_cxx_source_compiles([[
#include <cstddef>
#include <cstdint>
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }
]] BREACH_HAVE_LIBFUZZER)
unset(CMAKE_REQUIRED_FLAGS)
unset(CMAKE_REQUIRED_LINK_OPTIONS)
if(NOT BREACH_HAVE_LIBFUZZER)
  message(FATAL_ERROR "BREACH_FUZZ=ON: ${CMAKE_CXX_COMPILER} cannot link -fsanitize=fuzzer "
    "(on Debian 12 the libFuzzer runtime is in libclang-rt-14-dev)")
endif()

get_target_property(BREACH_TOML_INCLUDE tomlplusplus::tomlplusplus INTERFACE_INCLUDE_DIRECTORIES)
add_executable(fuzz_scene_reader
  fuzz_scene_reader.cpp
  ${PROJECT_SOURCE_DIR}/core/scene/scene_reader.cpp
  ${PROJECT_SOURCE_DIR}/core/scene/names.cpp)
target_include_directories(fuzz_scene_reader PRIVATE ${PROJECT_SOURCE_DIR} ${BREACH_TOML_INCLUDE})
target_compile_definitions(fuzz_scene_reader PRIVATE BREACH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(fuzz_scene_reader PRIVATE fmt::fmt-header-only)
# toml_config.h says why NDEBUG is undefined and what replaces it.
target_compile_options(fuzz_scene_reader PRIVATE
  ${BREACH_WARNINGS} ${BREACH_FUZZ_FLAGS} ${BREACH_FUZZ_IGNORE}
  -UNDEBUG -include ${CMAKE_CURRENT_SOURCE_DIR}/toml_config.h)
target_link_options(fuzz_scene_reader PRIVATE ${BREACH_FUZZ_FLAGS})
