# Modules in dependency order (DESIGN.md §2); each links only to those above.
add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(map)
add_subdirectory(field)
add_subdirectory(sim)
add_subdirectory(topo)
add_subdirectory(plan)
add_subdirectory(camera)
