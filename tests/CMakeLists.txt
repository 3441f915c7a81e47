include(GoogleTest)

# Unit and physics tests (CPU). Every *.cpp under tests/<room>/ joins one executable per
# label so that `ctest -L <label>` selects them.
function(breach_test_exe name label)
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${ARGN})
  if(NOT srcs)
    return()
  endif()
  add_executable(${name} ${srcs})
  target_link_libraries(${name} PRIVATE breach_core GTest::gtest GTest::gtest_main)
  target_compile_options(${name} PRIVATE ${BREACH_WARNINGS})
  gtest_discover_tests(${name}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    PROPERTIES LABELS ${label}
    DISCOVERY_TIMEOUT 60)
endfunction()

breach_test_exe(breach_unit_tests unit
  ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/scene/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/boundaries/*.cpp)
breach_test_exe(breach_validation_tests validation
  ${CMAKE_CURRENT_SOURCE_DIR}/validation/*.cpp)
breach_test_exe(breach_gpu_tests gpu
  ${CMAKE_CURRENT_SOURCE_DIR}/gpu/*.cpp)

# Command-line tests: the executable itself, as a user calls it.
add_test(NAME cli.version COMMAND breach --version)
set_tests_properties(cli.version PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "Breach [0-9]")

if(BREACH_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
