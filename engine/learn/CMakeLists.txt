# engine/learn: networks, PPO, SAC, DQN, replay, checkpoints, the background Trainer,
# metrics logs. LibTorch is private (only networks/ppo/sac/dqn/algorithm .cpp files
# include it); public headers are torch-free.
grove_library(learn TORCH grove::env nlohmann_json::nlohmann_json OpenSSL::Crypto Threads::Threads)

# TEMPORARY: until engine/env implements VecEnv (vec_env.cpp) the learning tests link
# a minimal sequential VecEnv from tests/engine/learn/support. Removed automatically
# (the env glob re-runs CMake) once the real one lands.
if(NOT EXISTS ${PROJECT_SOURCE_DIR}/engine/env/vec_env.cpp)
  target_sources(grove_learn PRIVATE ${PROJECT_SOURCE_DIR}/tests/engine/learn/support/vec_env_fallback.cpp)
endif()
