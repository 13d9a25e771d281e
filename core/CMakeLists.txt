# ricecal_core: the DEM engine (../shared/DESIGN.md §3). Knows nothing of rice.
# Public headers sit at this folder's root; internals under detail/, force and
# bond laws under models/.
add_library(ricecal_core STATIC
  bond.cpp
  clump.cpp
  hinged_body.cpp
  material.cpp
  output.cpp
  scene.cpp
  simulation.cpp
  simulation_readout.cpp
  time_step.cpp
  wall.cpp
  detail/body_forces.cpp
  detail/bond_pass.cpp
  detail/cell_grid.cpp
  detail/contact_pass.cpp
  detail/integrator.cpp
  detail/neighbours.cpp
  detail/wall_geometry.cpp
  models/bond_model_registry.cpp
  models/contact_model_registry.cpp
  models/damping_model_registry.cpp
  models/hertz_mindlin.cpp
  models/parallel_bond.cpp
  models/rolling_model_registry.cpp
)
# Include as <core/scene.hpp>, <core/simulation.hpp>, ...
target_include_directories(ricecal_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ricecal_core PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX ricecal_options)

ricecal_add_test(NAME core_tests
  SOURCES
    bond_test.cpp
    clump_test.cpp
    contact_test.cpp
    simulation_test.cpp
  LIBS ricecal_core)
