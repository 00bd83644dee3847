# engine/learn: networks, PPO, SAC, DQN, replay, checkpoints, the background Trainer,
# metrics logs, distributed training (distributed/). LibTorch is private: only
# networks/ppo/sac/dqn.cpp and distributed/gloo_communicator.cpp include it; every
# public header is torch-free.
grove_library(learn TORCH grove::env nlohmann_json::nlohmann_json OpenSSL::Crypto Threads::Threads)
# c10d's Gloo process group is compiled into Debian's libtorch_cpu (Torch's CMake config
# defines USE_C10D_GLOO); its header needs libgloo-dev's headers and its library
# (scripts/deps.txt).
target_link_libraries(grove_learn PRIVATE gloo)
