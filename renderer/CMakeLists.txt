add_subdirectory(rib)
add_subdirectory(state)
