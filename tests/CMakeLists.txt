# One GoogleTest executable per source area, mirroring engine/, render/ and app/.
find_package(GTest REQUIRED)
include(GoogleTest)

# grove_test(AREA DIR deps...): tests/DIR/*.cpp -> grove_test_AREA, discovered into CTest.
function(grove_test area dir)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT srcs)
    return()
  endif()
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
  gtest_discover_tests(grove_test_${area} DISCOVERY_TIMEOUT 120
    PROPERTIES LABELS ${area} TIMEOUT 600)
endfunction()

grove_test(model engine/model grove::model)
grove_test(sim engine/sim grove::sim grove::model)
grove_test(env engine/env grove::env)
grove_test(reward engine/reward grove::reward)
grove_test(learn engine/learn grove::learn)
grove_test(plan engine/plan grove::plan)
grove_test(eval engine/eval grove::eval)
grove_test(project engine/project grove::project)
grove_test(render render grove::render)
if(GROVE_BUILD_APP)
  grove_test(app app grove::project grove::render)
endif()
