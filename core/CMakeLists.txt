add_subdirectory(grasp)
add_subdirectory(scene)
