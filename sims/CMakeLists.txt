# ricecal_sims: the rice plant and its virtual lab tests (../shared/DESIGN.md §2).
# Uses core/. The article's numbers live in data/article_defaults.json, which
# is embedded at build time as a header (no file is read at run time).

set(RICECAL_EMBED_NAME article_defaults)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/data/article_defaults.json RICECAL_EMBED_TEXT)
configure_file(data/embed_json.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/article_defaults_json.hpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS data/article_defaults.json)

add_library(ricecal_sims
  article_data.cpp
  bending_test.cpp
  bond_classes.cpp
  bond_derivation.cpp
  plant_geometry.cpp
  plant_options.cpp
  plant_scene.cpp
  sample_test.cpp
  virtual_tests.cpp
  geometry_vtk.cpp
  material_set.cpp
  test_options.cpp
  sims_error.cpp
)
target_include_directories(ricecal_sims
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(ricecal_sims PUBLIC ricecal_core nlohmann_json::nlohmann_json Eigen3::Eigen ricecal_options)

ricecal_add_test(NAME sims_tests
  SOURCES
    bond_derivation_test.cpp
    plant_geometry_test.cpp
    plant_scene_test.cpp
    test_options_test.cpp
  LIBS ricecal_sims)
