# Tests of the video assembly (video/): ffprobe on the outputs, every frame decoded
# back with libavcodec and compared against its source.
find_package(nlohmann_json CONFIG REQUIRED)
ribfarm_gtest(video_tests
  SOURCES VideoTestSupport.cpp VideoEncoderTest.cpp OrderedFrameAppenderTest.cpp EncodeCommandTest.cpp
  LIBS ribfarm_video PkgConfig::FFMPEG PkgConfig::OIIO nlohmann_json::nlohmann_json
  LABELS unit)
add_dependencies(video_tests ribfarm-encode)
