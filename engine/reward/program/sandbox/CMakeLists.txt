# grove_reward_core: what both grove_reward and its sandbox child need (compile, normalise,
# validate, dry batches, the child protocol). Built once and linked by both, so the
# LibTorch translation units are compiled once.
set(R ${CMAKE_CURRENT_SOURCE_DIR}/..)
add_library(grove_reward_core STATIC
  ${R}/reward_program.cpp ${R}/normalize.cpp ${R}/python_text.cpp ${R}/reward_inputs.cpp ${R}/validate_program.cpp
  ${R}/sandbox_protocol.cpp ${R}/state_batches.cpp ${R}/subprocess.cpp ${R}/source_limits.cpp
  ${R}/op_allowlist.cpp ${R}/sandbox_session.cpp)
target_include_directories(grove_reward_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(grove_reward_core PUBLIC grove::model nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE ${GROVE_TORCH_LIBS})
target_compile_definitions(grove_reward_core PRIVATE
  GROVE_REWARD_SANDBOX_PATH="$<TARGET_FILE:grove-reward-sandbox>")

# grove-reward-sandbox: the child process untrusted reward code runs in (validation and
# every call of a sandboxed program); isolation.cpp: seccomp, Landlock, namespaces, rlimits.
add_executable(grove-reward-sandbox main.cpp isolation.cpp probe.cpp)
target_link_libraries(grove-reward-sandbox PRIVATE grove_reward_core ${GROVE_TORCH_LIBS})
