# Inside engine: project -> {learn, plan, pose, lang, eval} -> reward -> env -> sim -> model.
# Nothing here links GL, GLFW or ImGui.
add_subdirectory(model)
add_subdirectory(sim)
add_subdirectory(env)
add_subdirectory(reward)
add_subdirectory(learn)
add_subdirectory(plan)
add_subdirectory(eval)
add_subdirectory(pose)
add_subdirectory(robot)
add_subdirectory(project)
add_subdirectory(track)
