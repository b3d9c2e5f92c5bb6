# Host simulator of the robot in its world (host only). See docs/ARCHITECTURE.md.
add_executable(aibo-sim aibo_sim_main.cpp)
target_link_libraries(aibo-sim PRIVATE aibo_hal_sim aibo_fw_runtime aibo_common_flags)
target_compile_options(aibo-sim PRIVATE ${AIBO_WARNINGS})
