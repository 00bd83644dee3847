# engine/learn: networks, PPO, SAC, DQN, replay, checkpoints, the background Trainer,
# metrics logs. LibTorch is private: only networks/ppo/sac/dqn.cpp include it (through
# the internal networks.h); every public header is torch-free.
grove_library(learn TORCH grove::env nlohmann_json::nlohmann_json OpenSSL::Crypto Threads::Threads)
