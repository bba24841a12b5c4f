# The image writers: a colour TIFF through libtiff alone, read back with OpenImageIO itself.
ribfarm_gtest(imageio_tests
  SOURCES TiffWriterTest.cpp
  LIBS ribfarm_imageio PkgConfig::OIIO)
