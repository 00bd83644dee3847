# grove (CLI): one file per subcommand in app/cli/, the `grove bench` benchmarks in app/bench/.
# grove-studio: app/studio/ + app/panels/. Both link app/media/ (added from the top level).
file(GLOB grove_cli_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
add_executable(grove ${grove_cli_srcs})
target_link_libraries(grove PRIVATE grove::project grove::render grove::media grove::pose grove::robot grove::track)
target_include_directories(grove PRIVATE ${PROJECT_SOURCE_DIR})

# ---- grove-studio: Dear ImGui 1.86 (libimgui-dev) + GLFW 3 + the shared renderer ----
# libimgui-dev ships its GLFW/OpenGL3 backends as sources (sometimes gzipped) under
# /usr/share/doc; they are copied (or decompressed) into the build dir at configure time.
pkg_check_modules(IMGUI IMPORTED_TARGET imgui)
pkg_check_modules(GLFW3 IMPORTED_TARGET glfw3)
set(GROVE_IMGUI_BACKENDS_DIR "/usr/share/doc/libimgui-dev/examples/backends"
    CACHE PATH "where libimgui-dev keeps imgui_impl_*.cpp")
set(studio_backend_srcs)
foreach(b imgui_impl_glfw imgui_impl_opengl3)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/imgui_backends/${b}.cpp)
  if(EXISTS ${GROVE_IMGUI_BACKENDS_DIR}/${b}.cpp)
    configure_file(${GROVE_IMGUI_BACKENDS_DIR}/${b}.cpp ${out} COPYONLY)
  elseif(EXISTS ${GROVE_IMGUI_BACKENDS_DIR}/${b}.cpp.gz AND NOT EXISTS ${out})
    file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/imgui_backends)
    execute_process(COMMAND gzip -dc ${GROVE_IMGUI_BACKENDS_DIR}/${b}.cpp.gz
                    OUTPUT_FILE ${out} RESULT_VARIABLE rc)
    if(rc)
      message(FATAL_ERROR "could not decompress ${b}.cpp.gz")
    endif()
  endif()
  if(EXISTS ${out})
    list(APPEND studio_backend_srcs ${out})
  endif()
endforeach()
# Dear ImGui 1.86's GL loader declares `GL3WglProc ptr[53]` in union GL3WProcs but loads 54 entry
# points into it (ocornut/imgui#4830, fixed in 1.87): the last write is past the array's end,
# undefined behaviour that UBSan stops grove-studio on at start. The backend is compiled from a copy
# that includes a corrected copy of the loader (by another name, so that no cached object built
# against the packaged header is reused). A no-op once the package ships the fix.
set(imgui_gl_backend ${CMAKE_CURRENT_BINARY_DIR}/imgui_backends/imgui_impl_opengl3.cpp)
set(imgui_gl_loader /usr/include/imgui/backends/imgui_impl_opengl3_loader.h)
if(EXISTS ${imgui_gl_backend} AND EXISTS ${imgui_gl_loader})
  set(fixed_dir ${CMAKE_CURRENT_BINARY_DIR}/imgui_backends)
  file(READ ${imgui_gl_loader} text)
  string(REPLACE "GL3WglProc ptr[53];" "GL3WglProc ptr[54];" text "${text}")
  file(CONFIGURE OUTPUT ${fixed_dir}/imgui_impl_opengl3_loader_fixed.h CONTENT "${text}" @ONLY)
  file(READ ${imgui_gl_backend} text)
  string(REPLACE "#include \"imgui_impl_opengl3_loader.h\"" "#include \"imgui_impl_opengl3_loader_fixed.h\""
         text "${text}")
  file(CONFIGURE OUTPUT ${fixed_dir}/imgui_impl_opengl3_fixed.cpp CONTENT "${text}" @ONLY)
  list(REMOVE_ITEM studio_backend_srcs ${imgui_gl_backend})
  list(APPEND studio_backend_srcs ${fixed_dir}/imgui_impl_opengl3_fixed.cpp)
endif()
list(LENGTH studio_backend_srcs n_backends)
if(IMGUI_FOUND AND GLFW3_FOUND AND n_backends EQUAL 2)
  # The studio in three folders: core/ (commands, state, script, frame stats, settings: UI-free,
  # a library the app tests link), parts/ (the controller and the bridge to the engine session)
  # and ui/ (window, app, viewport, main) with the panels in app/panels/.
  file(GLOB studio_core_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/studio/core/*.cpp)
  add_library(grove_studio_core STATIC ${studio_core_srcs})
  target_include_directories(grove_studio_core PUBLIC ${PROJECT_SOURCE_DIR})
  # grove::eval: the live no-fall rule and joint angles (core/live_inspector.cpp), as the report has them.
  target_link_libraries(grove_studio_core PUBLIC grove::model grove::eval PkgConfig::TOMLPP
                        nlohmann_json::nlohmann_json Threads::Threads)
  file(GLOB studio_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/studio/parts/*.cpp
       ${CMAKE_CURRENT_SOURCE_DIR}/studio/ui/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/panels/*.cpp)
  add_library(grove_studio_backends STATIC ${studio_backend_srcs})
  target_include_directories(grove_studio_backends PUBLIC /usr/include/imgui/backends)
  target_link_libraries(grove_studio_backends PUBLIC PkgConfig::IMGUI PkgConfig::GLFW3)
  target_compile_options(grove_studio_backends PRIVATE -w)
  add_executable(grove-studio ${studio_srcs})
  target_include_directories(grove-studio PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(grove-studio PRIVATE grove_studio_core grove_studio_backends grove::project
                        grove::render grove::media grove::plan grove::learn grove::reward Threads::Threads)
else()
  message(WARNING "grove-studio not built: needs libimgui-dev (pkg-config imgui), "
                  "libglfw3-dev (pkg-config glfw3) and the ImGui backends in ${GROVE_IMGUI_BACKENDS_DIR}")
endif()
