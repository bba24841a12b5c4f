// Keys, endpoint and network checks, job limits, and the worker's refusals inside a task's
// sandbox (RunProgram, archive names leaving the job).
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>

#include "proto/CurveKeys.h"
#include "server/JobLimits.h"
#include "server/MessageLimits.h"
#include "server/OutputRoots.h"
#include "server/Scheduler.h"
#include "server/RibPortAccess.h"
#include "worker/TaskMemory.h"
#include "worker/TaskRenderer.h"
#include "proto/Wire.h"
#include "tests/support/ScratchDir.h"

namespace fs = std::filesystem;
using namespace ribfarm;

namespace {

mode_t modeOf(const std::string& path) {
  struct stat st {};
  stat(path.c_str(), &st);
  return st.st_mode & 0777;
}

}  // namespace

TEST(CurveKeys, KeygenWritesASecretOnlyItsOwnerReadsAndAPublicKeyThatMatches) {
  ASSERT_TRUE(proto::curveAvailable());
  ribfarm::testing::ScratchDir dir("ribfarm-security");
  const proto::CurveKeyPair pair = proto::generateCurveKeyPair();
  ASSERT_EQ(proto::writeCurveKeyPair(dir.path + "/node", pair), "");
  EXPECT_EQ(modeOf(dir.path + "/node.key"), 0600u);
  EXPECT_EQ(modeOf(dir.path + "/node.pub"), 0644u);
  std::string error;
  auto secret = proto::readSecretKeyFile(dir.path + "/node.key", error);
  ASSERT_TRUE(secret) << error;
  EXPECT_EQ(secret->secretKey, pair.secretKey);
  EXPECT_EQ(secret->publicKey, pair.publicKey);  // derived from the secret
  EXPECT_EQ(proto::readPublicKeyFile(dir.path + "/node.pub", error).value_or(""), pair.publicKey);
  // Never overwritten: a second keygen under the same name would lock every peer out.
  EXPECT_EQ(proto::writeCurveKeyPair(dir.path + "/node", proto::generateCurveKeyPair()), dir.path + "/node.key exists; not overwritten");
  EXPECT_EQ(proto::readPublicKeyFile(dir.path + "/node.pub", error).value_or(""), pair.publicKey);
}

TEST(CurveKeys, RefusesSecretsOthersCanReadAndMalformedKeysByLine) {
  ribfarm::testing::ScratchDir dir("ribfarm-security");
  const proto::CurveKeyPair pair = proto::generateCurveKeyPair();
  std::string error;
  const std::string open = dir.write("open.key", pair.secretKey + "\n", 0644);
  EXPECT_FALSE(proto::readSecretKeyFile(open, error));
  EXPECT_EQ(error, open + ": a secret key file must not be readable by others (chmod 600)");
  // Group-readable, as a Kubernetes Secret mounted for the pod's fsGroup is: accepted.
  EXPECT_TRUE(proto::readSecretKeyFile(dir.write("group.key", pair.secretKey + "\n", 0440), error)) << error;
  const std::string bad = dir.write("bad.pub", "# a comment\n\nnot-a-key\n");
  EXPECT_FALSE(proto::readPublicKeyFile(bad, error));
  EXPECT_EQ(error, bad + ":3: not a CURVE key (40 Z85 characters)");
  const std::string empty = dir.write("empty.pub", "# nothing\n");
  EXPECT_FALSE(proto::readPublicKeyFile(empty, error));
  EXPECT_EQ(error, empty + ": holds no key");
}

TEST(CurveKeys, AuthorisedKeysAreEveryPubFileOfADirectory) {
  ribfarm::testing::ScratchDir dir("ribfarm-security");
  const auto a = proto::generateCurveKeyPair(), b = proto::generateCurveKeyPair();
  dir.write("keys/a.pub", a.publicKey + "\n");
  dir.write("keys/b.pub", "# two keys\n" + b.publicKey + "\n" + a.publicKey + "\n");
  dir.write("keys/notes.txt", "not read\n");
  std::string error;
  auto keys = proto::readAuthorizedKeys(dir.path + "/keys", error);
  EXPECT_EQ(error, "");
  ASSERT_EQ(keys.size(), 3u);
  std::set<std::string> distinct;
  for (const auto& k : keys) distinct.insert(k.first);
  EXPECT_EQ(distinct, (std::set<std::string>{a.publicKey, b.publicKey}));
}

TEST(CurveKeys, ABrokenFileOrDirectoryCostsOnlyItsOwnKeys) {
  ribfarm::testing::ScratchDir dir("ribfarm-security");
  const auto a = proto::generateCurveKeyPair();
  dir.write("keys/a.pub", a.publicKey + "\n");
  const std::string broken = dir.write("keys/broken.pub", "# half written\nnot-a-key\n");
  std::string error;
  auto keys = proto::readAuthorizedKeys(dir.path + "/keys", error);
  EXPECT_EQ(error, broken + ":2: not a CURVE key (40 Z85 characters)");
  ASSERT_EQ(keys.size(), 1u);
  EXPECT_EQ(keys[0].first, a.publicKey);
  fs::create_directory_symlink("loop", dir.path + "/loop");
  keys = proto::readAuthorizedKeys(dir.path + "/loop", error);
  EXPECT_TRUE(keys.empty());
  EXPECT_EQ(error.rfind(dir.path + "/loop: cannot be read", 0), 0u) << error;
}

TEST(CurveKeys, OnlyIpcAndLoopbackCountAsLocal) {
  EXPECT_TRUE(proto::isLocalEndpoint("ipc:///tmp/x/coordinator"));
  EXPECT_TRUE(proto::isLocalEndpoint("inproc://x"));
  EXPECT_TRUE(proto::isLocalEndpoint("tcp://127.0.0.1:7370"));
  EXPECT_TRUE(proto::isLocalEndpoint("tcp://127.1.2.3:7370"));
  EXPECT_TRUE(proto::isLocalEndpoint("tcp://localhost:7370"));
  EXPECT_TRUE(proto::isLocalEndpoint("tcp://[::1]:7370"));
  EXPECT_FALSE(proto::isLocalEndpoint("tcp://0.0.0.0:7370"));
  EXPECT_FALSE(proto::isLocalEndpoint("tcp://*:7370"));
  EXPECT_FALSE(proto::isLocalEndpoint("tcp://10.0.0.5:7370"));
  EXPECT_FALSE(proto::isLocalEndpoint("tcp://eth0:7370"));
}

TEST(RibPortAccess, NetworksTokensAndTheLoopbackDefault) {
  auto net = server::parseIpv4Network("10.1.0.0/16");
  ASSERT_TRUE(net);
  EXPECT_TRUE(net->contains(0x0A01FF01));
  EXPECT_FALSE(net->contains(0x0A020001));
  EXPECT_FALSE(server::parseIpv4Network("10.1.0.0/33"));
  EXPECT_FALSE(server::parseIpv4Network("10.1.0/8"));
  EXPECT_FALSE(server::parseIpv4Network("10.1.0.0/"));
  EXPECT_TRUE(server::parseIpv4Network("0.0.0.0/0")->contains(0xC0A80001));

  std::string error;
  auto loopbackOnly = server::RibPortAccess::make({}, "", 16, 60, error);
  ASSERT_TRUE(loopbackOnly);
  EXPECT_TRUE(loopbackOnly->allows(0x7F000001));
  EXPECT_FALSE(loopbackOnly->allows(0x0A000001));

  EXPECT_FALSE(server::RibPortAccess::make({"10.0.0.0/8", "nonsense"}, "", 16, 60, error));
  EXPECT_EQ(error, "--rib-allow \"nonsense\" is not an IPv4 network like 10.0.0.0/8");

  ribfarm::testing::ScratchDir dir("ribfarm-security");
  const std::string shortToken = dir.write("short", "abc\n");
  EXPECT_FALSE(server::RibPortAccess::make({}, shortToken, 16, 60, error));
  EXPECT_EQ(error, "--rib-token-file " + shortToken + ": the token must be at least 16 characters");
  auto withToken = server::RibPortAccess::make({"10.0.0.0/8"}, dir.write("token", "0123456789abcdefXYZ\n"), 16, 60, error);
  ASSERT_TRUE(withToken) << error;
  EXPECT_FALSE(withToken->allows(0x7F000001));  // networks given: loopback is no longer implied
  EXPECT_TRUE(withToken->allows(0x0A0B0C0D));
  EXPECT_TRUE(withToken->tokenMatches("##ribfarm-token 0123456789abcdefXYZ"));
  EXPECT_FALSE(withToken->tokenMatches("##ribfarm-token 0123456789abcdefXYz"));
  EXPECT_FALSE(withToken->tokenMatches("##ribfarm-token 0123456789abcdef"));
  EXPECT_FALSE(withToken->tokenMatches("WorldBegin"));
}

TEST(JobLimits, EachErrorNamesItsLimitTheValueAndTheFrame) {
  server::JobLimits limits;
  limits.ribBytes = 1000;
  limits.resolution = 64;
  limits.frames = 3;
  limits.tasks = 8;
  limits.taskSeconds = 2;
  EXPECT_EQ(server::checkJobBytes(limits, 1000), "");
  EXPECT_EQ(server::checkJobBytes(limits, 1001), "limit --max-rib-bytes: the job's RIB and files are 1001 bytes, over the limit of 1000");
  EXPECT_EQ(server::checkResolution(limits, 7, 64, 64), "");
  EXPECT_EQ(server::checkResolution(limits, 7, 65, 10), "frame 7: limit --max-resolution: 65x10 pixels, over the limit of 64 on a side");
  EXPECT_EQ(server::checkFrameCount(limits, 4), "limit --max-frames: the job has 4 frames, over the limit of 3");
  EXPECT_EQ(server::checkTaskCount(limits, 9), "limit --max-tasks: the job has 9 tasks, over the limit of 8");
  limits.taskMemoryBytes = 1000;
  EXPECT_EQ(server::checkTaskMemory(limits, 11, 1000, "worker w1"), "");
  EXPECT_EQ(server::checkTaskMemory(limits, 11, 4096, "worker w1"),
            "task 11: limit --max-task-memory: the render took 4096 bytes, over the limit of 1000 on worker w1");
  EXPECT_EQ(server::checkTaskSeconds(limits, 11, 1.5, "worker w1"), "");
  EXPECT_EQ(server::checkTaskSeconds(limits, 11, 3.25, "worker w1"),
            "task 11: limit --max-task-seconds: ran 3.2 s, over the limit of 2 s on worker w1");
  EXPECT_EQ(server::checkTaskSeconds(limits, 11, 3.25, "worker w1", 4), "");
  EXPECT_EQ(server::checkTaskSeconds(limits, 11, 4.5, "worker w1", 4),
            "task 11: limit --max-task-seconds (the job's): ran 4.5 s, over the limit of 4 s on worker w1");
  EXPECT_EQ(server::JobLimits{}.taskSeconds, 3600) << "the default a studio would choose: an hour";
}

TEST(Limits, AWorkerWhoseLeasesExpireGetsHalfItsSlotsUntilAResultIsAccepted) {
  server::Scheduler s(server::SchedulerSettings{3, 100, 1});  // never kept off the job: its slots alone
  s.addJob(1, 0);
  for (server::TaskId t = 1; t <= 40; ++t) s.addTask(t, 1);
  s.addWorker("w", 8);
  std::vector<server::Lease> held;
  while (auto l = s.assign("w")) held.push_back(*l);
  EXPECT_EQ(held.size(), 8u);
  EXPECT_EQ(s.effectiveSlots("w"), 8);
  s.leaseExpired("w");
  s.complete(held.back(), false);
  held.pop_back();
  EXPECT_EQ(s.effectiveSlots("w"), 4);
  EXPECT_FALSE(s.assign("w")) << "7 held, 4 allowed";
  for (int i = 0; i < 3; ++i) {
    s.leaseExpired("w");
    s.complete(held.back(), false);
    held.pop_back();
  }
  EXPECT_EQ(s.effectiveSlots("w"), 1) << "never below one";
  EXPECT_FALSE(s.assign("w"));
  EXPECT_TRUE(s.complete(held.back(), true).kind == server::Verdict::Accepted);
  held.pop_back();
  EXPECT_EQ(s.effectiveSlots("w"), 8);
  int more = 0;
  while (s.assign("w")) ++more;
  EXPECT_EQ(more, 5) << "3 held, 8 allowed again";
}

TEST(Limits, MessageSizesAreReadFromFieldHeadersAlone) {
  v1::Envelope e;
  e.set_version(proto::kProtocolVersion);
  v1::TaskResult* r = e.mutable_result();
  r->set_task_id(7);
  r->set_lease_id(9);
  r->set_lease_token(std::string(16, 's'));
  r->set_error(std::string(10000, 'e'));
  r->mutable_tile()->set_rgba_zstd(std::string(100000, 'p'));
  const std::string bytes = e.SerializeAsString();
  EXPECT_EQ(server::envelopeBody(bytes), v1::Envelope::kResult);
  auto head = server::resultHead(bytes);
  ASSERT_TRUE(head);
  EXPECT_EQ(head->task_id(), 7u);
  EXPECT_EQ(head->lease_id(), 9u);
  EXPECT_EQ(head->lease_token(), std::string(16, 's'));
  EXPECT_FALSE(head->has_tile());
  EXPECT_EQ(head->error(), "") << "fields over 4 KiB are left out";
  v1::Envelope submit;
  submit.mutable_submit()->set_rib("x");
  EXPECT_EQ(server::envelopeBody(submit.SerializeAsString()), v1::Envelope::kSubmit);
  EXPECT_EQ(server::envelopeBody("\xff\xff"), -1);
  EXPECT_EQ(server::envelopeBody(""), 0);
  EXPECT_EQ(server::resultBytesFor(100), 2000u + 15u + (1u << 20));
}

namespace {

// A task whose frame RIB is `rib`, rendered by the worker's task renderer in a sandbox.
v1::TaskResult renderInSandbox(const ribfarm::testing::ScratchDir& dir, const std::string& rib) {
  dir.write("sandbox/frame.rib", rib);
  v1::TaskOffer offer;
  offer.set_task_id(1);
  offer.set_frame(1);
  offer.mutable_rib()->set_path("frame.rib");
  offer.mutable_crop()->set_xmax(1);
  offer.mutable_crop()->set_ymax(1);
  const worker::TaskStop carryOn;
  return worker::renderTask(offer, dir.path + "/sandbox", 1, carryOn);
}

std::string frameRib(const std::string& world) {
  return "Format 8 8 1\nDisplay \"out.tif\" \"file\" \"rgba\"\nFrameBegin 1\nWorldBegin\n" + world +
         "Sphere 1 -1 1 360\nWorldEnd\nFrameEnd\n";
}

}  // namespace

// Nor is the task a success without the geometry the program would have made: it fails
// with the refusal, as a frame missing an archive does.
TEST(WorkerRefusals, RunProgramIsNeverRunAndFailsTheTask) {
  ribfarm::testing::ScratchDir dir("ribfarm-security");
  const std::string marker = dir.path + "/ran";
  v1::TaskResult r = renderInSandbox(
      dir, frameRib("Procedural \"RunProgram\" [\"/usr/bin/touch " + marker + "\" \"\"] [-1 1 -1 1 -1 1]\n"));
  EXPECT_FALSE(fs::exists(marker));
  EXPECT_FALSE(r.ok());
  EXPECT_FALSE(r.has_tile());
  EXPECT_EQ(r.error(), "frame 1:5: Procedural: RunProgram \"/usr/bin/touch " + marker +
                           "\" refused: running programs named in a RIB is disabled (GraphicsStateSettings::allowRunProgram)");
}

TEST(WorkerRefusals, ArchivesOutsideTheJobFailTheTaskByName) {
  ribfarm::testing::ScratchDir dir("ribfarm-security");
  dir.write("secret.rib", "Sphere 1 -1 1 360\n");
  for (const std::string& name : {std::string("../secret.rib"), dir.path + "/secret.rib", std::string("a/../../secret.rib")}) {
    v1::TaskResult r = renderInSandbox(dir, frameRib("ReadArchive \"" + name + "\"\n"));
    EXPECT_FALSE(r.ok()) << name;
    // Named as the job knows the file (the frame by its number), not by the sandbox's frame.rib.
    EXPECT_EQ(r.error().rfind("frame 1:5: ReadArchive: ", 0), 0u) << r.error();
    EXPECT_EQ(r.error().find("frame.rib"), std::string::npos) << r.error();
    EXPECT_EQ(r.error().find(dir.path + "/sandbox"), std::string::npos) << r.error();
    EXPECT_NE(r.error().find(name), std::string::npos) << r.error();
    EXPECT_FALSE(r.has_tile());
  }
  v1::TaskResult inside = renderInSandbox(dir, frameRib(""));
  EXPECT_TRUE(inside.ok()) << inside.error();
}

TEST(WireText, InvalidUtf8IsEscapedSoMessagesStillParse) {
  EXPECT_EQ(proto::utf8Text("abuse.rib:1: unknown request 'Wor\xFFld' \xC3\xA9"), "abuse.rib:1: unknown request 'Wor\\xFFld' \xC3\xA9");
  EXPECT_EQ(proto::utf8Text("\xC0\x80"), "\\xC0\\x80");          // overlong NUL
  EXPECT_EQ(proto::utf8Text("\xED\xA0\x80"), "\\xED\\xA0\\x80");  // a surrogate
  EXPECT_EQ(proto::utf8Text("\xF0\x9F\x8E\xA5 cut \xE2\x82"), "\xF0\x9F\x8E\xA5 cut \\xE2\\x82");
  v1::JobStatus status;
  status.set_log(proto::utf8Text(std::string("line \0\xFE\xFF end", 12)));
  v1::JobStatus back;
  EXPECT_TRUE(back.ParseFromString(status.SerializeAsString()));
  EXPECT_EQ(back.log(), std::string("line \0\\xFE\\xFF end", 18));
}

TEST(TaskMemory, MeasuresThePeakGrowthEvenWhenTheMemoryIsGivenBack) {
  worker::TaskMemory memory;
  {
    std::vector<char> block(size_t(64) << 20);
    for (size_t i = 0; i < block.size(); i += 4096) block[i] = char(i);  // resident, not just reserved
    EXPECT_EQ(block[4096], char(4096));
  }
  const uint64_t growth = memory.peakGrowth();
  EXPECT_GE(growth, uint64_t(60) << 20);
  EXPECT_LT(growth, uint64_t(1) << 30);
  worker::TaskMemory idle;
  EXPECT_LT(idle.peakGrowth(), uint64_t(8) << 20);
}
