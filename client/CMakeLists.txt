add_subdirectory(ri)
add_subdirectory(ribtool)
add_subdirectory(ribfarm)
