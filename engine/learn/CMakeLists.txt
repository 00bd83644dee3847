# engine/learn: networks, PPO, SAC, DQN, replay, checkpoints, the background Trainer,
# metrics logs. LibTorch is private: only networks/ppo/sac/dqn.cpp include it (through
# the internal networks.h); every public header is torch-free.
grove_library(learn TORCH grove::env nlohmann_json::nlohmann_json OpenSSL::Crypto Threads::Threads)

# TEMPORARY: until engine/env implements VecEnv / StepBatch::resize, the learning tests
# link minimal stand-ins from tests/engine/learn/support. They drop out by themselves
# (the env glob re-runs CMake) once the real files land.
if(NOT EXISTS ${PROJECT_SOURCE_DIR}/engine/env/vec_env.cpp)
  target_sources(grove_learn PRIVATE ${PROJECT_SOURCE_DIR}/tests/engine/learn/support/vec_env_fallback.cpp)
  if(NOT EXISTS ${PROJECT_SOURCE_DIR}/engine/env/step_batch.cpp)
    target_sources(grove_learn PRIVATE ${PROJECT_SOURCE_DIR}/tests/engine/learn/support/step_batch_fallback.cpp)
  endif()
endif()
