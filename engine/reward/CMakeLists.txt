# grove_reward: reward programs (TorchScript), prompt builder, authors, scorers, regeneration.
# LibTorch is private; only reward_program.cpp (and score/ files) include its headers.
# The sandbox main is built only into grove-reward-sandbox; the core sources only into
# grove_reward_core (sandbox/CMakeLists.txt), which grove_reward links.
set(GROVE_REWARD_CORE reward_program.cpp normalize.cpp python_text.cpp reward_inputs.cpp validate_program.cpp
  sandbox_protocol.cpp state_batches.cpp subprocess.cpp source_limits.cpp op_allowlist.cpp sandbox_session.cpp)
list(TRANSFORM GROVE_REWARD_CORE PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/sandbox/main.cpp ${CMAKE_CURRENT_SOURCE_DIR}/sandbox/isolation.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/sandbox/probe.cpp ${GROVE_REWARD_CORE}
  PROPERTIES HEADER_FILE_ONLY ON)
# score/ (helper "score") needs OpenCV (image preprocessing) and zlib as well.
# env/step_batch.h is used header-only, so grove::env (and sim, ODE) is not linked.
# cpp-httplib (Debian ships it compiled: -lcpp-httplib, https through OpenSSL): score/ downloads, chat.
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
grove_library(reward TORCH grove::model nlohmann_json::nlohmann_json OpenSSL::SSL OpenSSL::Crypto
  ZLIB::ZLIB ${OpenCV_LIBS} Threads::Threads PkgConfig::HTTPLIB)
add_subdirectory(sandbox)
target_link_libraries(grove_reward PUBLIC grove_reward_core)
add_dependencies(grove_reward grove-reward-sandbox)
# Every file that includes httplib.h must see the same configuration (the classes change
# layout with SSL support): https for all of grove_reward, and for anything linking it.
target_compile_definitions(grove_reward PUBLIC CPPHTTPLIB_OPENSSL_SUPPORT)
