# Compile options every ricecal target gets: warnings (as errors in CI), and
# the sanitizers when RICECAL_SANITIZE is on. Third-party headers are included
# as SYSTEM by their imported targets, so -Werror applies to our code only.
add_library(ricecal_options INTERFACE)
target_compile_options(ricecal_options INTERFACE -Wall -Wextra -Wpedantic)
if(RICECAL_WERROR)
  target_compile_options(ricecal_options INTERFACE -Werror)
endif()
if(RICECAL_NATIVE)
  target_compile_options(ricecal_options INTERFACE -march=native)
endif()
if(RICECAL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "RICECAL_FUZZ needs clang (libFuzzer): cmake --preset fuzz uses clang++-14")
  endif()
  set(RICECAL_SANITIZE ON)
  # Coverage feedback for libFuzzer in every library; the fuzz targets link its main.
  target_compile_options(ricecal_options INTERFACE -fsanitize=fuzzer-no-link)
endif()
if(RICECAL_SANITIZE)
  target_compile_options(ricecal_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  # GCC 12's flow analysis sees through the sanitizer instrumentation badly and
  # reports std::variant storage as "maybe uninitialized" (a false positive);
  # the warning stays on in every other build.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(ricecal_options INTERFACE -Wno-maybe-uninitialized)
  endif()
  target_link_options(ricecal_options INTERFACE -fsanitize=address,undefined)
endif()

# One Catch2 main for every test executable, compiled once.
add_library(ricecal_catch_main OBJECT ${PROJECT_SOURCE_DIR}/tests/catch_main.cpp)
target_link_libraries(ricecal_catch_main PUBLIC Catch2::Catch2)

# ricecal_add_test(NAME <exe> SOURCES <files...> LIBS <libs...>)
# A test executable whose Catch2 test cases are registered with CTest one by
# one. Catch tags become CTest labels via the [tag] names; long validations
# carry the tag [long] and are excluded from the default run (ctest -LE long).
function(ricecal_add_test)
  cmake_parse_arguments(T "" "NAME" "SOURCES;LIBS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES} $<TARGET_OBJECTS:ricecal_catch_main>)
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} Catch2::Catch2 ricecal_options)
  # Two discoveries: everything but [long] (the default suite), and the
  # [long] validations under the CTest label "long" (ctest -L long).
  # One label each: Catch's discovery script flattens a list-valued
  # property, so "a;b" would not reach CTest as two labels. For the same
  # reason a test case name must not hold ';' (CTest would run a cut name
  # that matches nothing); --warn NoTests makes such a run fail instead of
  # passing with no test run.
  catch_discover_tests(${T_NAME}
    TEST_SPEC "~[long]"
    EXTRA_ARGS --warn NoTests
    TEST_PREFIX "${T_NAME}: "
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    PROPERTIES LABELS "${T_NAME}")
  catch_discover_tests(${T_NAME}
    TEST_SPEC "[long]"
    EXTRA_ARGS --warn NoTests
    TEST_PREFIX "${T_NAME}: "
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    PROPERTIES LABELS long)
endfunction()
