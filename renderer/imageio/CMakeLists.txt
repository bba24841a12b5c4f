# The image library (ImageLibrary.h): ribfarm-oiio.so, the module that is the one part of
# ribfarm linking OpenImageIO, and libribfarm_imageio, its interface and the loader every
# program that reads or writes images links instead (ImageModule.h). The module is found on
# the programs' run path (the top CMakeLists.txt sets it) and installed in lib/ribfarm.
add_library(ribfarm-oiio MODULE OiioImageLibrary.cpp)
set_target_properties(ribfarm-oiio PROPERTIES PREFIX "")
target_link_libraries(ribfarm-oiio PRIVATE PkgConfig::OIIO)
ribfarm_warnings(ribfarm-oiio)
install(TARGETS ribfarm-oiio LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/ribfarm)

# Colour TIFF files, what most renders write, are written with libtiff itself (TiffWriter.h).
add_library(ribfarm_imageio STATIC ImageModule.cpp TiffWriter.cpp WriteImage.cpp)
target_compile_definitions(ribfarm_imageio PRIVATE RIBFARM_IMAGE_MODULE="$<TARGET_FILE_NAME:ribfarm-oiio>")
target_link_libraries(ribfarm_imageio PRIVATE ${CMAKE_DL_LIBS} PkgConfig::TIFF)
# A program that links the loader finds the module built beside it.
add_dependencies(ribfarm_imageio ribfarm-oiio)
ribfarm_warnings(ribfarm_imageio)
