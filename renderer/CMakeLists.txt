add_subdirectory(rib)
add_subdirectory(state)
add_subdirectory(geometry)
