# ricecal_base: what every layer shares — the error shape, the JSON input path,
# checked numbers, atomic output files. Nothing here knows DEM, statistics or rice.
add_library(ricecal_base
  atomic_file.cpp
  finite.cpp
  json_number.cpp
  json_text.cpp
  name_rules.cpp
  detail/source_text.cpp
  detail/strict_json_builder.cpp
  detail/temporary_name.cpp
)
target_include_directories(ricecal_base PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include>)
target_link_libraries(ricecal_base PUBLIC nlohmann_json::nlohmann_json PRIVATE ricecal_options)

ricecal_add_test(NAME base_tests
  SOURCES
    atomic_file_test.cpp
    finite_test.cpp
    json_number_test.cpp
    json_text_test.cpp
    name_rules_test.cpp
  LIBS ricecal_base)

# Speed of the strict reader against nlohmann's plain parse (a measurement): base_json_bench [FILE] [REPEATS]
add_executable(base_json_bench bench/json_text_bench.cpp)
target_link_libraries(base_json_bench PRIVATE ricecal_base ricecal_options)
