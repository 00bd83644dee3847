# libFuzzer targets (clang only; configure with -DGROVE_FUZZ=ON, see scripts/fuzz.sh).
# Everything in this build is compiled with -fsanitize=fuzzer-no-link,address,undefined
# (top-level CMakeLists.txt); the targets link the libFuzzer driver.
# Readers that live in Torch-linking libraries are compiled here from their own sources
# (they do not use LibTorch), so no Torch code is built with the fuzzer flags.
set(root ${PROJECT_SOURCE_DIR})
function(grove_fuzz name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${root})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endfunction()

grove_fuzz(fuzz_mjcf fuzz_model.cpp)
target_compile_definitions(fuzz_mjcf PRIVATE GROVE_FUZZ_FORMAT="mjcf")
target_link_libraries(fuzz_mjcf PRIVATE grove::sim grove::model)
grove_fuzz(fuzz_urdf fuzz_model.cpp)
target_compile_definitions(fuzz_urdf PRIVATE GROVE_FUZZ_FORMAT="urdf")
target_link_libraries(fuzz_urdf PRIVATE grove::sim grove::model)
grove_fuzz(fuzz_states_csv fuzz_states_csv.cpp)
target_link_libraries(fuzz_states_csv PRIVATE grove::sim)
grove_fuzz(fuzz_pose fuzz_pose.cpp)
target_link_libraries(fuzz_pose PRIVATE grove::model)
grove_fuzz(fuzz_toml fuzz_toml.cpp)
target_link_libraries(fuzz_toml PRIVATE grove::model PkgConfig::TOMLPP)
grove_fuzz(fuzz_checkpoint fuzz_checkpoint.cpp ${root}/engine/learn/checkpoint.cpp ${root}/engine/learn/sha256.cpp)
target_link_libraries(fuzz_checkpoint PRIVATE nlohmann_json::nlohmann_json OpenSSL::Crypto)
# The reward normaliser: its sources live in grove_reward_core (Torch-linking), compiled here alone.
grove_fuzz(fuzz_reward_source fuzz_reward_source.cpp ${root}/engine/reward/program/normalize.cpp
  ${root}/engine/reward/program/python_text.cpp ${root}/engine/reward/program/source_limits.cpp ${root}/engine/reward/program/reward_inputs.cpp)
target_link_libraries(fuzz_reward_source PRIVATE grove::model)
