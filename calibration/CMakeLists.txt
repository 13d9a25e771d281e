# ricecal_calibration: study schema, runner, cache, stages, compare, diagnose,
# reports; and the `ricecal` command line (cli/).
# Uses doe/, sims/, core/.

# --- the command line -------------------------------------------------------
add_executable(ricecal
  cli/main.cpp
  cli/verb_registry.cpp
)
target_compile_definitions(ricecal PRIVATE RICECAL_VERSION="${PROJECT_VERSION}")
target_link_libraries(ricecal PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json ricecal_options)
set_target_properties(ricecal PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
