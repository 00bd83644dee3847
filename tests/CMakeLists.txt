# One GoogleTest executable per source area, mirroring engine/, render/ and app/.
find_package(GTest REQUIRED)
include(GoogleTest)

# Per-test CTest timeout. The sanitizer build runs everything 2-10x slower (the CLI tests train
# and render through an instrumented grove): a longer limit there, the same assertions.
set(grove_test_timeout 600)
if(GROVE_SANITIZE)
  set(grove_test_timeout 3000)
endif()

# grove_test(AREA DIR deps...): tests/DIR/*.cpp -> grove_test_AREA, discovered into CTest.
function(grove_test area dir)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT srcs)
    return()
  endif()
  # One naming rule: tests for foo.cpp live in foo_test.cpp.
  foreach(src ${srcs})
    if(NOT src MATCHES "_test\\.cpp$")
      message(FATAL_ERROR "${src}: test files are named <file>_test.cpp")
    endif()
  endforeach()
  add_executable(grove_test_${area} ${srcs})
  target_link_libraries(grove_test_${area} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main Threads::Threads)
  target_include_directories(grove_test_${area} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(grove_test_${area} PRIVATE
    GROVE_TESTDATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/testdata"
    GROVE_BINARY_DIR="${PROJECT_BINARY_DIR}")
  if(area STREQUAL "app" AND TARGET grove)
    target_compile_definitions(grove_test_${area} PRIVATE GROVE_CLI="$<TARGET_FILE:grove>")
    add_dependencies(grove_test_${area} grove)
  endif()
  if(area STREQUAL "app" AND TARGET grove-studio)
    target_compile_definitions(grove_test_${area} PRIVATE GROVE_STUDIO="$<TARGET_FILE:grove-studio>")
    add_dependencies(grove_test_${area} grove-studio)
    target_link_libraries(grove_test_${area} PRIVATE grove_studio_core)
  endif()
  gtest_discover_tests(grove_test_${area} DISCOVERY_TIMEOUT 120
    PROPERTIES LABELS ${area} TIMEOUT ${grove_test_timeout})
endfunction()

grove_test(model engine/model grove::model)
grove_test(sim engine/sim grove::sim grove::model)
grove_test(env engine/env grove::env)
grove_test(reward engine/reward grove::reward)
grove_test(reward_program engine/reward/program grove::reward)
grove_test(reward_author engine/reward/author grove::reward)
grove_test(score engine/reward/score grove::reward grove::render grove::learn grove::env)
grove_test(learn engine/learn grove::learn)
grove_test(plan engine/plan grove::plan grove::reward)
grove_test(eval engine/eval grove::eval)
grove_test(robot engine/robot grove::robot grove::project)
grove_test(project engine/project grove::project)
grove_test(pose engine/pose grove::pose grove::render)
grove_test(render render grove::render grove::media)  # app/media's jobs are tested beside the renderer
if(GROVE_BUILD_APP)
  grove_test(app app grove::project grove::render grove::pose)
endif()
grove_test(track engine/track grove::track grove::project)
