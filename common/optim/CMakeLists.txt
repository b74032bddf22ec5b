# common/optim: GA, PSO, PIO, IPIO and a random-search baseline behind one interface
# (paper section 4, Table 1; DESIGN.md section 7).
upwash_add_library(optim
  src/optimiser.cpp src/batch_evaluator.cpp src/search_run.cpp src/genetic_algorithm.cpp
  src/particle_swarm.cpp src/pigeon_inspired.cpp src/random_search.cpp src/benchmark_functions.cpp)
target_include_directories(upwash_optim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(upwash_optim PUBLIC Threads::Threads)
