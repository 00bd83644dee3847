# grove (CLI): one file per subcommand in app/cli/. grove-studio: app/studio/ + app/panels/.
file(GLOB grove_cli_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(grove ${grove_cli_srcs})
target_link_libraries(grove PRIVATE grove::project grove::render)
target_include_directories(grove PRIVATE ${PROJECT_SOURCE_DIR})
