# f15check: the command-line entry point (top floor: may use everything below).
add_executable(f15check main.cpp progress.cpp eval_command.cpp run_command.cpp report_command.cpp drift_commands.cpp)
target_link_libraries(f15check PRIVATE f15_reports f15_aircraft f15_model f15_reference nlohmann_json::nlohmann_json CLI11::CLI11)
target_compile_definitions(f15check PRIVATE F15CHECK_VERSION="${PROJECT_VERSION}")
