// The encode subcommand, parsed in process the way ribfarm's main does, and the standalone
// ribfarm-encode program.
#include <CLI/CLI.hpp>

#include <fstream>

#include "tests/support/ShellCommand.h"
#include "tests/video/VideoTestSupport.h"
#include "video/EncodeCommand.h"

namespace ribfarm::video::test {
namespace {

int runEncode(std::vector<std::string> args) {
  CLI::App app{"test"};
  addEncodeCommand(app);
  std::reverse(args.begin(), args.end());  // CLI11 takes the arguments last-first
  try {
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  return 0;
}

TEST(EncodeCommandTest, EncodesFramesWithItsOptions) {
  ScratchDir dir;
  std::vector<std::string> args = {"encode"};
  for (int i = 0; i < 6; ++i) {
    args.push_back(dir.file("f" + std::to_string(i) + ".tif"));
    writeImage(args.back(), syntheticFrame(40, 30, i));
  }
  std::string out = dir.file("out.avi");
  for (std::string a : {"-o", out.c_str(), "--fps", "12", "--codec", "ffv1"}) args.push_back(a);
  EXPECT_EQ(runEncode(args), 0);
  Probe p = probe(out);
  EXPECT_EQ(p.codec, "ffv1");
  EXPECT_EQ(p.frames, 6);
  EXPECT_EQ(p.frameRate, "12/1");
  EXPECT_NEAR(p.duration, 0.5, 0.002);
}

TEST(EncodeCommandTest, FailuresReturnOneWithoutAVideo) {
  ScratchDir dir;
  std::string out = dir.file("out.mp4");
  EXPECT_EQ(runEncode({"encode", dir.file("missing.png"), "-o", out}), 1);
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_NE(runEncode({"encode", dir.file("f.png"), "-o", out, "--codec", "vp9"}), 0);
}

TEST(EncodeCommandTest, RefusesToOverwriteWithoutForce) {
  ScratchDir dir;
  const std::string frame = dir.file("f.png"), out = dir.file("out.mkv");
  writeImage(frame, syntheticFrame(32, 24, 0));
  std::ofstream(out) << "an earlier file by the same name";
  const auto before = std::filesystem::file_size(out);
  EXPECT_EQ(runEncode({"encode", frame, "-o", out}), 2);
  EXPECT_EQ(std::filesystem::file_size(out), before);
  EXPECT_EQ(runEncode({"encode", frame, "-o", out, "--force"}), 0);
  EXPECT_EQ(probe(out).frames, 1);
}

TEST(EncodeCommandTest, StandaloneProgram) {
  ScratchDir dir;
  std::string command = RIBFARM_BINARY_DIR "/video/ribfarm-encode encode";
  for (int i = 0; i < 3; ++i) {
    std::string frame = dir.file("f" + std::to_string(i) + ".png");
    writeImage(frame, syntheticFrame(64, 48, i));
    command += " '" + frame + "'";
  }
  std::string out = dir.file("standalone.mp4");
  command += " -o '" + out + "' --crf 20 --preset veryfast > /dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0);
  Probe p = probe(out);
  EXPECT_EQ(p.codec, "h264");
  EXPECT_EQ(p.frames, 3);
  EXPECT_EQ(p.width, 64);
}

TEST(EncodeCommandTest, StandaloneProgramCountsOneFrameInTheSingular) {
  ScratchDir dir;
  const std::string frame = dir.file("f.png"), out = dir.file("one.mkv");
  writeImage(frame, syntheticFrame(32, 24, 0));
  auto [status, output] = ribfarm::test::runShell(RIBFARM_BINARY_DIR "/video/ribfarm-encode encode '" + frame +
                                                  "' -o '" + out + "'");
  EXPECT_EQ(status, 0) << output;
  EXPECT_NE(output.find(out + ": 1 frame, 32x24, ffv1 in mkv"), std::string::npos) << output;
  // Again: the file exists now, so the program refuses, naming the option that overwrites.
  std::tie(status, output) = ribfarm::test::runShell(RIBFARM_BINARY_DIR "/video/ribfarm-encode encode '" + frame +
                                                     "' -o '" + out + "'");
  EXPECT_EQ(status, 2) << output;
  EXPECT_NE(output.find("ribfarm encode: " + out + " exists; give --force to overwrite it"), std::string::npos) << output;
}

}  // namespace
}  // namespace ribfarm::video::test
