# services/lab: upwash-lab, the offline CLI. One file per subcommand; plots/ holds the matplotlib scripts.
add_executable(upwash-lab main.cpp support.cpp model_options.cpp wake_cmd.cpp map_cmd.cpp sim_cmd.cpp compare_cmd.cpp
                          tuned_option.cpp tune_cmd.cpp montecarlo_cmd.cpp montecarlo_study.cpp merge_cmd.cpp
                          figures_cmd.cpp formation_cmd.cpp robustness_cmd.cpp points_csv.cpp
                          params_cmd.cpp)
target_link_libraries(upwash-lab PRIVATE upwash::study upwash::sim upwash::config upwash::aero CLI11::CLI11 nlohmann_json::nlohmann_json
                                         Threads::Threads)
upwash_target_defaults(upwash-lab)
target_link_libraries(upwash-lab PRIVATE upwash::program)  # --version; plots/ and scenarios from the install
upwash_install_program(upwash-lab)
