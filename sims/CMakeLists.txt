# ricecal_sims: the rice plant and its virtual lab tests (../shared/DESIGN.md §2).
# Uses base/ and core/. The article's numbers live in data/article_defaults.json, which
# is embedded at build time as a header (no file is read at run time).

set(RICECAL_EMBED_NAME article_defaults)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/data/article_defaults.json RICECAL_EMBED_TEXT)
configure_file(data/embed_json.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/article_defaults_json.hpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS data/article_defaults.json)

add_library(ricecal_sims
  article_data.cpp
  effects/air_drag.cpp
  effects/bond_plasticity.cpp
  effects/bond_strength_scatter.cpp
  effects/effect_registry.cpp
  effects/effect_settings.cpp
  effects/loading_rate.cpp
  effects/moisture.cpp
  effects/node_stiffening.cpp
  effects/pivot_friction.cpp
  effects/seeded_effects.cpp
  effects/stalk_site.cpp
  effects/stalk_taper.cpp
  error.cpp
  field_table.cpp
  lab/bending.cpp
  lab/bending_result.cpp
  lab/bending_analytic.cpp
  lab/bending_curve.cpp
  lab/derive_bonds.cpp
  lab/heap_profile.cpp
  lab/impact_settle.cpp
  lab/junction.cpp
  lab/junction_cut.cpp
  lab/junction_hand.cpp
  lab/lab_settings.cpp
  lab/particle_factory.cpp
  lab/pendulum.cpp
  lab/plant_report.cpp
  lab/run_options.cpp
  lab/stack.cpp
  lab/tensile_shear.cpp
  lab/threshing.cpp
  lab/threshing_result.cpp
  lab/threshing_count.cpp
  lab/threshing_step.cpp
  lab/virtual_test_registry.cpp
  plant/bond_classes.cpp
  plant/bond_derivation.cpp
  plant/coarse_spike.cpp
  plant/coarse_stalk.cpp
  plant/geometry_vtk.cpp
  plant/material_set.cpp
  plant/plant_geometry.cpp
  plant/plant_options.cpp
  plant/plant_scene.cpp
)
target_include_directories(ricecal_sims
  PUBLIC ${PROJECT_SOURCE_DIR}
  PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(ricecal_sims PUBLIC ricecal_base ricecal_core nlohmann_json::nlohmann_json Eigen3::Eigen ricecal_options)

ricecal_add_test(NAME sims_tests
  SOURCES
    effects/bond_strength_scatter_test.cpp
    effects/effect_dem_test.cpp
    effects/effect_physics_test.cpp
    effects/effect_test.cpp
    field_table_test.cpp
    lab/bending_analytic_test.cpp
    lab/bending_fast_path_test.cpp
    lab/bending_test.cpp
    lab/impact_settle_test.cpp
    lab/junction_test.cpp
    lab/junction_structure_test.cpp
    lab/lab_settings_test.cpp
    lab/particle_factory_test.cpp
    lab/run_options_test.cpp
    lab/stack_test.cpp
    lab/tensile_shear_test.cpp
    lab/threshing_step_test.cpp
    lab/threshing_test.cpp
    lab/virtual_test_registry_test.cpp
    plant/bond_derivation_test.cpp
    plant/coarse_spike_test.cpp
    plant/coarse_stalk_test.cpp
    plant/plant_geometry_test.cpp
    plant/plant_scene_test.cpp
  LIBS ricecal_sims)

# The command line end to end (`ricecal` is defined in calibration/).
add_test(NAME "sims cli: ricecal sim --list exits 0" COMMAND ricecal sim --list)
add_test(NAME "sims cli: ricecal sim derive-bonds prints the Table A7 comparison" COMMAND ricecal sim derive-bonds)
set_tests_properties("sims cli: ricecal sim derive-bonds prints the Table A7 comparison" PROPERTIES PASS_REGULAR_EXPRESSION "Verdicts and what the data imply")
add_test(NAME "sims cli: ricecal sim plant reads the example settings" COMMAND ricecal sim plant ${PROJECT_SOURCE_DIR}/studies/sims/plant.json --json)
set_tests_properties("sims cli: ricecal sim plant reads the example settings" PROPERTIES PASS_REGULAR_EXPRESSION "\"primary_stalks\": 7878")
add_test(NAME "sims cli: a span longer than the sample exits 2 naming the field"
  COMMAND sh -c "$<TARGET_FILE:ricecal> sim bending ${CMAKE_CURRENT_SOURCE_DIR}/testdata/span_too_long.json 2>&1; test $? -eq 2")
set_tests_properties("sims cli: a span longer than the sample exits 2 naming the field" PROPERTIES PASS_REGULAR_EXPRESSION "/bending/span_m: 0.16 m exceeds")
add_test(NAME "sims cli: ricecal sim --effects --json prints the effects catalog" COMMAND ricecal sim --effects --json)
set_tests_properties("sims cli: ricecal sim --effects --json prints the effects catalog" PROPERTIES PASS_REGULAR_EXPRESSION "\"name\": \"loading_rate\"")
add_test(NAME "sims cli: ricecal sim bending-analytic prints the beam formula's peak" COMMAND ricecal sim bending-analytic --json)
set_tests_properties("sims cli: ricecal sim bending-analytic prints the beam formula's peak" PROPERTIES PASS_REGULAR_EXPRESSION "\"limited_by\": \"descent\"")
add_test(NAME "sims cli: an unknown effect exits 2 naming its path"
  COMMAND sh -c "$<TARGET_FILE:ricecal> sim bending-analytic ${CMAKE_CURRENT_SOURCE_DIR}/testdata/unknown_effect.json 2>&1; test $? -eq 2")
set_tests_properties("sims cli: an unknown effect exits 2 naming its path" PROPERTIES PASS_REGULAR_EXPRESSION "sims.settings.180\\] /effects/humidity")
add_test(NAME "sims cli: ricecal sim junction-tensile pulls the grain off at the calibration's sigma_c A"
  COMMAND ricecal sim junction-tensile ${PROJECT_SOURCE_DIR}/studies/sims/junction-tensile-threshing45.json --json)
set_tests_properties("sims cli: ricecal sim junction-tensile pulls the grain off at the calibration's sigma_c A" PROPERTIES PASS_REGULAR_EXPRESSION "\"failure_force_N\": 0\\.86")
add_test(NAME "sims cli: ricecal sim junction-tensile pulls a branch off the rachis at its one bond's sigma_c A"
  COMMAND ricecal sim junction-tensile ${PROJECT_SOURCE_DIR}/studies/sims/junction-tensile-primary_branches-rachis.json --json)
set_tests_properties("sims cli: ricecal sim junction-tensile pulls a branch off the rachis at its one bond's sigma_c A" PROPERTIES PASS_REGULAR_EXPRESSION "\"failure_force_N\": 7\\.9[67]")
add_test(NAME "sims cli: an unknown test exits 2" COMMAND sh -c "$<TARGET_FILE:ricecal> sim no-such-test; test $? -eq 2")

# Long validations ([long]: CTest label "long", excluded from the default
# suite; run with `ctest --preset long`). Tens of minutes on a loaded machine.
ricecal_add_test(NAME sims_long_tests
  SOURCES lab/bending_long_test.cpp lab/threshing_long_test.cpp
  LIBS ricecal_sims)
