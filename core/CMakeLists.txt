# core: the physics. Links the standard library and Eigen only.
add_library(sievelab_core STATIC
  contact/contact_law.cpp
  contact/impact_probe.cpp
  contact/resolved_step.cpp
  contact/restitution.cpp
  contact/time_step.cpp
  io/state_cycles.cpp
  io/state_file.cpp
  mesh/bead_mesh.cpp
  mesh/mesh.cpp
  mesh/plate_mesh.cpp
  mesh/woven_mesh.cpp
  model/scene.cpp
  neighbor/verlet_list.cpp
  sim/auto_step.cpp
  sim/bed.cpp
  sim/bed_bottom.cpp
  sim/cycle_blocking.cpp
  sim/diagnostics.cpp
  sim/energy.cpp
  sim/memory_estimate.cpp
  sim/particles.cpp
  sim/preflight.cpp
  sim/simulation.cpp
  sim/world.cpp
  # the step: its order (step), the passes' scheduling and pass A (step_passes), where the
  # blocks are cut (block_balance), passes B and C (contact_pass), the pair constants built with
  # the list (pair_table)
  sim/step.cpp
  sim/step_passes.cpp
  sim/block_balance.cpp
  sim/contact_pass.cpp
  sim/pair_table.cpp
  util/cpu_clones.cpp
  util/thread_pool.cpp)
target_include_directories(sievelab_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sievelab_core PUBLIC Eigen3::Eigen Threads::Threads)
sievelab_target_defaults(sievelab_core)
