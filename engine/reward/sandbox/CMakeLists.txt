# grove-reward-sandbox: the child process validate_program() runs untrusted reward code in.
# It compiles the few reward sources it needs itself (it cannot link grove_reward, which
# depends on it being built).
set(R ${CMAKE_CURRENT_SOURCE_DIR}/..)
add_executable(grove-reward-sandbox main.cpp
  ${R}/reward_program.cpp ${R}/normalize.cpp ${R}/reward_inputs.cpp ${R}/validate_program.cpp
  ${R}/sandbox_protocol.cpp ${R}/state_batches.cpp ${R}/subprocess.cpp)
target_include_directories(grove-reward-sandbox PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(grove-reward-sandbox PRIVATE ${GROVE_TORCH_LIBS} nlohmann_json::nlohmann_json
  Threads::Threads)
