# grove_reward, by responsibility: program/ (reward programs: TorchScript compile, normalise,
# validate, dry batches, the sandbox child), author/ (offline and LLM authors, prompt builder),
# score/ (CLIP, Pose2CLIP, chat scorers); the combined reward, regeneration, posture and expert
# terms in this folder compose them. LibTorch is private; only program/reward_program.cpp (and
# score/ files) include its headers. The sandbox main is built only into grove-reward-sandbox;
# program/'s sources only into grove_reward_core (program/sandbox/CMakeLists.txt), which
# grove_reward links.
set(GROVE_REWARD_CORE reward_program.cpp normalize.cpp python_text.cpp reward_inputs.cpp validate_program.cpp
  sandbox_protocol.cpp state_batches.cpp subprocess.cpp source_limits.cpp op_allowlist.cpp sandbox_session.cpp)
list(TRANSFORM GROVE_REWARD_CORE PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/program/)
set(S ${CMAKE_CURRENT_SOURCE_DIR}/program/sandbox)
set_source_files_properties(${S}/main.cpp ${S}/isolation.cpp ${S}/probe.cpp ${GROVE_REWARD_CORE}
  PROPERTIES HEADER_FILE_ONLY ON)
# score/ (helper "score") needs OpenCV (image preprocessing) and zlib as well.
# env/step_batch.h is used header-only, so grove::env (and sim, ODE) is not linked.
# cpp-httplib (Debian ships it compiled: -lcpp-httplib, https through OpenSSL): score/ downloads, chat.
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
grove_library(reward TORCH grove::model nlohmann_json::nlohmann_json OpenSSL::SSL OpenSSL::Crypto
  ZLIB::ZLIB ${OpenCV_LIBS} Threads::Threads PkgConfig::HTTPLIB)
add_subdirectory(program/sandbox)
target_link_libraries(grove_reward PUBLIC grove_reward_core)
add_dependencies(grove_reward grove-reward-sandbox)
# Every file that includes httplib.h must see the same configuration (the classes change
# layout with SSL support): https for all of grove_reward, and for anything linking it.
target_compile_definitions(grove_reward PUBLIC CPPHTTPLIB_OPENSSL_SUPPORT)
