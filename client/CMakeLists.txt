add_subdirectory(ri)
add_subdirectory(ribtool)
