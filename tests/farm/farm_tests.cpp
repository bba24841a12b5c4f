// The farm end to end with real processes on ipc: frames from workers are the frames
// ribrender makes, whatever happens to the workers and the coordinator on the way.
#include <gtest/gtest.h>
#include <httplib.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <thread>

#include "client/farmclient/JobFetch.h"
#include "farm/BlobHash.h"
#include "tests/support/farm/FarmHarness.h"
#include "tests/support/farm/RibrenderFrames.h"
#ifdef RIBFARM_POSTGRESQL
#include "tests/support/postgres/PostgresServer.h"
#endif

using namespace ribfarm::test;
using namespace std::chrono_literals;
namespace fs = std::filesystem;

TEST(Farm, TwoWorkersRenderMultiFrameCorpusLikeRibrender) {
  FarmHarness farm;
  farm.startCoordinator();
  farm.startWorker();
  farm.startWorker();
  ASSERT_TRUE(farm.waitWorkers(2, 30s));
  const std::string rib = std::string(RIBFARM_SOURCE_DIR) + "/scenes/corpus/multi_frame.rib";
  uint64_t job = farm.submit(rib, farm.dir() + "/out");
  ASSERT_NE(job, 0u);
  auto status = farm.waitJob(job, 60s);
  ASSERT_TRUE(status);
  ASSERT_EQ(status->state(), "done") << framesText(*status);
  EXPECT_EQ(status->frames_done(), 3);
  expectFramesMatchRibrender(rib, farm.dir() + "/out", farm.dir() + "/ref", 3);
  // Both workers took part: each had a slot when the three frames were queued.
  auto workers = farm.client().workers();
  ASSERT_TRUE(workers);
  for (const auto& w : workers->workers()) EXPECT_GE(w.tasks_done(), 1u) << w.host();
}

TEST(Farm, BucketedStillIsStitchedBitIdentical) {
  FarmHarness farm;
  farm.startCoordinator();
  farm.startWorker();
  farm.startWorker();
  ASSERT_TRUE(farm.waitWorkers(2, 30s));
  const std::string rib = farm.writeFile("still.rib", animationRib(1, 97, 61, 2));
  uint64_t job = farm.submit(rib, farm.dir() + "/out", "3x2");
  auto status = farm.waitJob(job, 60s);
  ASSERT_TRUE(status);
  ASSERT_EQ(status->state(), "done") << framesText(*status);
  EXPECT_EQ(status->tasks_total(), 6);
  expectFramesMatchRibrender(rib, farm.dir() + "/out", farm.dir() + "/ref", 1);
}

TEST(Farm, SyntaxErrorFailsOnlyItsJobWithTheLine) {
  FarmHarness farm;
  farm.startCoordinator();
  farm.startWorker();
  const std::string bad = farm.writeFile("bad.rib",
                                         "FrameBegin 1\nDisplay \"bad.tif\" \"file\" \"rgb\"\nWorldBegin\n"
                                         "Sphere 1 -1 1 360\nSphere 1 -1 [ 1 360\nWorldEnd\nFrameEnd\n");
  const std::string good = farm.writeFile("good.rib", animationRib(2, 32, 24, 1));
  uint64_t badJob = farm.submit(bad, farm.dir() + "/bad");
  uint64_t goodJob = farm.submit(good, farm.dir() + "/good");
  auto badStatus = farm.waitJob(badJob, 30s);
  auto goodStatus = farm.waitJob(goodJob, 60s);
  ASSERT_TRUE(badStatus && goodStatus);
  EXPECT_EQ(badStatus->state(), "failed");
  EXPECT_NE(badStatus->error().find("bad.rib:5: Sphere"), std::string::npos) << badStatus->error();
  EXPECT_EQ(goodStatus->state(), "done") << framesText(*goodStatus);
  EXPECT_TRUE(fs::exists(farm.dir() + "/good/frame.0002.tif"));
  EXPECT_FALSE(fs::exists(farm.dir() + "/bad"));
}

TEST(Farm, FrameEveryWorkerFailsFailsWithTheWorkersErrorInsteadOfWaiting) {
  // Intake takes the frame (its options are sound), the worker fails to render it (a
  // singular camera). After three failures the only worker is excluded from the job while
  // the task has a retry left: the job fails with the worker's last error rather than wait.
  FarmHarness farm;
  farm.startCoordinator();
  farm.startWorker();
  ASSERT_TRUE(farm.waitWorkers(1, 30s));
  const std::string bad = farm.writeFile("unrenderable.rib",
                                         "FrameBegin 1\nDisplay \"bad.tif\" \"file\" \"rgb\"\nScale 0 0 0\n"
                                         "WorldBegin\nSphere 1 -1 1 360\nWorldEnd\nFrameEnd\n");
  uint64_t job = farm.submit(bad, farm.dir() + "/bad", "1x1");
  auto status = farm.waitJob(job, 60s);
  ASSERT_TRUE(status) << "the job waited for a worker that may run it";
  EXPECT_EQ(status->state(), "failed") << framesText(*status);
  EXPECT_EQ(status->error().rfind("frame 1: every worker failed it: worker ", 0), 0u) << status->error();
  EXPECT_NE(status->error().find("frame 1 not rendered"), std::string::npos) << status->error();
  ASSERT_EQ(status->frames_size(), 1);
  EXPECT_EQ(status->frames(0).state(), "failed");
  EXPECT_EQ(status->frames(0).errors_size(), 3) << "three attempts, then excluded: " << framesText(*status);
  EXPECT_NE(farm.coordinatorLog().find("every worker is excluded from the job"), std::string::npos);
}

TEST(Farm, RawRibPortTakesAStreamWithItsJobSettings) {
  FarmHarness farm;
  farm.startCoordinator({"--rib-port", "0", "--stream-out", farm.dir() + "/streams"});
  farm.startWorker();
  const std::string port = farm.ribPort();
  ASSERT_NE(port, "");
  // Option "ribfarm" wins over the ## structure comments.
  const std::string rib = farm.writeFile("stream.rib", "##Scene other\nOption \"ribfarm\" \"string name\" [\"shot\"] \"string outdir\" [\"s1\"]\n" +
                                                           animationRib(2, 32, 24, 1));
  std::string output;
  EXPECT_EQ(runProgram({RIBFARM_BIN, "stream", rib, "--port", port}, output), 0) << output;
  EXPECT_EQ(output, "job 1 submitted\n");
  auto status = farm.waitJob(1, 60s);
  ASSERT_TRUE(status);
  EXPECT_EQ(status->state(), "done") << framesText(*status);
  EXPECT_EQ(status->name(), "shot");
  expectFramesMatchRibrender(rib, farm.dir() + "/streams/s1", farm.dir() + "/ref", 2);

  const std::string bad = farm.writeFile("bad.rib", "WorldBegin\nSphere 1 [ 2\nWorldEnd\n");
  EXPECT_EQ(runProgram({RIBFARM_BIN, "stream", bad, "--port", port}, output), 1);
  EXPECT_NE(output.find("job 2 failed: <stream 127.0.0.1:"), std::string::npos) << output;
  EXPECT_NE(output.find(">:2: Sphere: "), std::string::npos) << output;
}

// A modeler streaming an animation: each frame renders as soon as its FrameEnd is in, while
// the connection is still open; the job ends with the stream.
TEST(Farm, RawRibPortRendersFramesWhileTheStreamIsOpen) {
  FarmHarness farm;
  farm.startCoordinator({"--rib-port", "0", "--stream-out", farm.dir() + "/streams"});
  farm.startWorker();
  const std::string port = farm.ribPort();
  ASSERT_NE(port, "");
  std::string rib = animationRib(2, 32, 24, 1);
  rib.insert(rib.find('\n') + 1, "##Scene streamed shot\n##Frames 2\n");
  const std::string path = farm.writeFile("stream.rib", rib);
  // Up to the start of frame 2: a RIB request ends where the next begins.
  const size_t cut = rib.find("FrameBegin 2\n") + std::string("FrameBegin 2\n").size();

  RibConnection stream(port);
  ASSERT_TRUE(stream.connected());
  ASSERT_TRUE(stream.send(std::string_view(rib).substr(0, cut)));
  std::optional<ribfarm::v1::JobStatus> open;
  FarmHarness::waitFor(
      [&] {
        auto jobs = farm.client().jobs(1);
        if (jobs && jobs->jobs_size() == 1) open = jobs->jobs(0);
        return open && open->frames_done() == 1;
      },
      60s);
  ASSERT_TRUE(open);
  EXPECT_EQ(open->frames_done(), 1) << open->state() << " " << open->error();
  EXPECT_TRUE(open->receiving());
  EXPECT_EQ(open->state(), "running");
  EXPECT_EQ(open->frames_total(), 1);
  EXPECT_EQ(open->frames_expected(), 2);  // ##Frames
  EXPECT_EQ(open->name(), "streamed shot");  // ##Scene
  EXPECT_TRUE(fs::exists(farm.dir() + "/streams/frame.0001.tif"));

  ASSERT_TRUE(stream.send(std::string_view(rib).substr(cut)));
  stream.end();
  EXPECT_EQ(stream.answer(), "job 1 submitted\n");
  auto status = farm.waitJob(1, 60s);
  ASSERT_TRUE(status);
  EXPECT_EQ(status->state(), "done") << framesText(*status);
  EXPECT_FALSE(status->receiving());
  expectFramesMatchRibrender(path, farm.dir() + "/streams", farm.dir() + "/ref", 2);

  // The command line wins over Option "ribfarm" and ##Scene.
  const std::string named = farm.writeFile("named.rib", "##Scene scene\nOption \"ribfarm\" \"string name\" [\"option\"]\n" +
                                                          animationRib(1, 16, 12, 1));
  std::string output;
  ASSERT_EQ(runProgram({RIBFARM_BIN, "-c", farm.endpoint(), "submit", named, "--name", "cli", "--out", farm.dir() + "/n", "--wait"},
                       output),
            0)
      << output;
  EXPECT_EQ(farm.client().jobs(2)->jobs(0).name(), "cli");
}

// A stream open when the coordinator dies is cut: its sender's connection is gone and the
// rest of the scene will not come. After the restart its job says so and has failed; the
// frames written before stay.
TEST(Farm, StreamCutByACoordinatorRestartFailsItsJobSayingSo) {
  FarmHarness farm;
  const std::vector<std::string> ribPort{"--rib-port", "0", "--stream-out", farm.dir() + "/streams"};
  const pid_t coordinator = farm.startCoordinator(ribPort);
  farm.startWorker();
  const std::string port = farm.ribPort();
  ASSERT_NE(port, "");
  const std::string rib = animationRib(3, 32, 24, 1);
  RibConnection stream(port);
  ASSERT_TRUE(stream.connected());
  ASSERT_TRUE(stream.send(rib.substr(0, rib.find("FrameBegin 2\n") + std::string("FrameBegin 2\n").size())));
  ASSERT_TRUE(FarmHarness::waitFor(
      [&] {
        auto s = farm.jobStatus(1);
        return s && s->frames_done() == 1;
      },
      60s));
  EXPECT_TRUE(farm.jobStatus(1)->receiving());
  FarmHarness::killNow(coordinator);
  farm.startCoordinator(ribPort);
  auto status = farm.waitJob(1, 60s);
  ASSERT_TRUE(status);
  EXPECT_EQ(status->state(), "failed");
  EXPECT_FALSE(status->receiving());
  EXPECT_EQ(status->error().rfind("its RIB stream <stream 127.0.0.1:", 0), 0u) << status->error();
  EXPECT_NE(status->error().find("> was cut off by a coordinator restart after 1 frame(s) had arrived"), std::string::npos)
      << status->error();
  EXPECT_EQ(status->frames_done(), 1);
  EXPECT_TRUE(fs::exists(farm.dir() + "/streams/frame.0001.tif"));
}

TEST(Farm, RunRendersOnALocalFarmAndExits) {
  FarmHarness scratch;
  const std::string rib = std::string(RIBFARM_SOURCE_DIR) + "/scenes/corpus/multi_frame.rib";
  std::string output;
  ASSERT_EQ(runProgram({RIBFARM_BIN, "run", rib, "-o", scratch.dir() + "/out", "--workers", "2"}, output), 0) << output;
  EXPECT_NE(output.find("done, 3/3 frames"), std::string::npos) << output;
  expectFramesMatchRibrender(rib, scratch.dir() + "/out", scratch.dir() + "/ref", 3);

  const std::string bad = scratch.writeFile("bad.rib", "FrameBegin 1\nWorldBegin\nSphere 1 -1 [ 1 360\nWorldEnd\nFrameEnd\n");
  EXPECT_EQ(runProgram({RIBFARM_BIN, "run", bad, "-o", scratch.dir() + "/bad"}, output), 1);
  EXPECT_NE(output.find("bad.rib:3: Sphere: "), std::string::npos) << output;
}

TEST(Farm, RunAppendsEveryFrameToTheVideoInOrder) {
  FarmHarness scratch;
  const std::string rib = scratch.writeFile("anim.rib", animationRib(4, 64, 48, 1));
  const std::string video = scratch.dir() + "/anim.mkv";  // FFV1: lossless
  std::string output;
  ASSERT_EQ(runProgram({RIBFARM_BIN, "run", rib, "-o", video, "--workers", "2"}, output), 0) << output;
  ASSERT_TRUE(fs::exists(video)) << output;
  std::string probe;
  ASSERT_EQ(runProgram({"/usr/bin/ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
                        "stream=codec_name,width,height,nb_read_frames", "-of", "csv=p=0", video},
                       probe),
            0)
      << probe;
  EXPECT_NE(probe.find("ffv1,64,48,4"), std::string::npos) << probe;
  expectFramesMatchRibrender(rib, scratch.dir() + "/anim_frames", scratch.dir() + "/ref", 4);

  // Frames of different sizes cannot share a video: the job fails naming the frame, its frames stay.
  const std::string mixed = std::string(RIBFARM_SOURCE_DIR) + "/scenes/corpus/multi_frame.rib";
  EXPECT_EQ(runProgram({RIBFARM_BIN, "run", mixed, "-o", scratch.dir() + "/mixed.mp4"}, output), 1);
  EXPECT_NE(output.find("video: "), std::string::npos) << output;
  EXPECT_NE(output.find("frame 2"), std::string::npos) << output;
  EXPECT_FALSE(fs::exists(scratch.dir() + "/mixed.mp4"));
  EXPECT_TRUE(fs::exists(scratch.dir() + "/mixed_frames/frame.0001.tif"));
}

// The video plays at the scene's frame rate: Option "user" "fps" as scenes/thesis writes it,
// overridden by Option "ribfarm" "fps".
TEST(Farm, VideoFrameRateFollowsTheScene) {
  FarmHarness scratch;
  auto frameRate = [&](const std::string& options) {
    const std::string rib = scratch.writeFile("fps.rib", options + animationRib(3, 32, 24, 1));
    const std::string video = scratch.dir() + "/fps.mkv";
    std::string output;
    EXPECT_EQ(runProgram({RIBFARM_BIN, "run", rib, "-o", video, "--workers", "1"}, output), 0) << output;
    std::string probe;
    EXPECT_EQ(runProgram({"/usr/bin/ffprobe", "-v", "error", "-select_streams", "v:0", "-show_entries",
                          "stream=r_frame_rate", "-of", "csv=p=0", video},
                         probe),
              0)
        << probe;
    return probe;
  };
  EXPECT_EQ(frameRate(""), "24/1\n");
  EXPECT_EQ(frameRate("Option \"user\" \"uniform float fps\" [12]\n"), "12/1\n");
  EXPECT_EQ(frameRate("Option \"user\" \"float fps\" [12]\nOption \"ribfarm\" \"int fps\" [30]\n"), "30/1\n");
}

// ribfarm fetch copies a job's frames and video out of the coordinator over its socket:
// byte for byte, in one chunk or in many.
TEST(Farm, FetchCopiesAJobsFramesAndVideo) {
  FarmHarness farm;
  farm.startCoordinator();
  farm.startWorker();
  const std::string rib = farm.writeFile("anim.rib", animationRib(3, 48, 32, 1));
  const std::string out = farm.dir() + "/out";
  std::string output;
  ASSERT_EQ(runProgram({RIBFARM_BIN, "-c", farm.endpoint(), "submit", rib, "--out", out, "--video", out + "/anim.mkv", "--wait"},
                       output),
            0)
      << output;
  std::vector<std::string> names{"anim.mkv", "frame.0001.tif", "frame.0002.tif", "frame.0003.tif"};
  auto expectCopies = [&](const std::string& dir) {
    size_t files = 0;
    for (const auto& e : fs::directory_iterator(dir)) {
      ++files;
      EXPECT_NE(std::find(names.begin(), names.end(), e.path().filename().string()), names.end()) << e.path();
    }
    EXPECT_EQ(files, names.size());
    for (const std::string& name : names) {
      SCOPED_TRACE(name);
      auto original = ribfarm::farm::readWholeFile(out + "/" + name);
      ASSERT_TRUE(original);
      EXPECT_EQ(ribfarm::farm::readWholeFile(dir + "/" + name), original);
    }
  };
  ASSERT_EQ(runProgram({RIBFARM_BIN, "-c", farm.endpoint(), "fetch", "1", "-o", farm.dir() + "/fetched"}, output), 0) << output;
  expectCopies(farm.dir() + "/fetched");
  auto chunked = ribfarm::farmclient::fetchJob(farm.client(), 1, farm.dir() + "/chunked", 1000);
  EXPECT_EQ(chunked.error, "");
  EXPECT_EQ(chunked.files.size(), names.size());
  expectCopies(farm.dir() + "/chunked");

  EXPECT_EQ(runProgram({RIBFARM_BIN, "-c", farm.endpoint(), "fetch", "7", "-o", farm.dir() + "/none"}, output), 1);
  EXPECT_NE(output.find("ribfarm: no job 7"), std::string::npos) << output;
  auto made_up = farm.client().fetch(1, "../state/state.sqlite");
  ASSERT_TRUE(made_up);
  EXPECT_EQ(made_up->error(), "job 1 has no file \"../state/state.sqlite\"");
  EXPECT_EQ(made_up->files_size(), 0);
}

TEST(Farm, SharedArchiveCrossesTheWireOncePerWorkerAndMetricsSayIt) {
  FarmHarness farm;
  farm.startCoordinator({"--metrics-port", "0"});
  farm.startWorker();
  const int port = metricsPort(farm);
  ASSERT_GT(port, 0);
  farm.writeFile("props/city.rib", "AttributeBegin\nTranslate 0 0.5 0\nSphere 0.5 -0.5 0.5 360\nAttributeEnd\n");
  std::string rib = "Option \"searchpath\" \"archive\" [\"props:&\"]\nFormat 48 32 1\n";
  for (int f = 1; f <= 4; ++f)
    rib += "FrameBegin " + std::to_string(f) + "\nDisplay \"city." + std::to_string(f) +
           ".tif\" \"file\" \"rgb\"\nTranslate 0 0 " + std::to_string(3 + f) +
           "\nWorldBegin\nSurface \"matte\"\nReadArchive \"city.rib\"\nWorldEnd\nFrameEnd\n";
  const std::string path = farm.writeFile("city_anim.rib", rib);
  auto status = farm.waitJob(farm.submit(path, farm.dir() + "/out"), 60s);
  ASSERT_TRUE(status);
  ASSERT_EQ(status->state(), "done") << framesText(*status);
  expectFramesMatchRibrender(path, farm.dir() + "/out", farm.dir() + "/ref", 4);

  httplib::Client http("127.0.0.1", port);
  auto response = http.Get("/metrics");
  ASSERT_TRUE(response);
  EXPECT_EQ(response->status, 200);
  // Four frame RIBs and the archive once: the worker's cache had it for frames 2 to 4.
  EXPECT_NE(response->body.find("ribfarm_blobs_served_total 5\n"), std::string::npos) << response->body;
  EXPECT_NE(response->body.find("ribfarm_tasks_done_total 4\n"), std::string::npos) << response->body;
  EXPECT_NE(response->body.find("ribfarm_workers 1\n"), std::string::npos) << response->body;
  EXPECT_NE(response->body.find("ribfarm_results_rejected_total 0\n"), std::string::npos) << response->body;
}

TEST(Farm, FinishedJobsLeaveMemoryAndAreReadBackFromTheStateDatabase) {
  FarmHarness farm;
  farm.startCoordinator({"--metrics-port", "0"});
  farm.startWorker();
  const int port = metricsPort(farm);
  ASSERT_GT(port, 0);
  httplib::Client http("127.0.0.1", port);
  auto inMemory = [&] {
    auto page = http.Get("/metrics");
    return page ? std::make_pair(metric(page->body, "ribfarm_jobs_in_memory"), metric(page->body, "ribfarm_tasks_in_memory"))
                : std::make_pair(-1L, -1L);
  };
  const std::string rib = farm.writeFile("anim.rib", animationRib(2, 16, 12, 1));
  auto first = farm.waitJob(farm.submit(rib, farm.dir() + "/out1"), 60s);
  ASSERT_TRUE(first);
  ASSERT_EQ(first->state(), "done") << framesText(*first);
  const auto afterOne = inMemory();
  EXPECT_EQ(afterOne, std::make_pair(0L, 0L)) << "nothing is left of a finished job";
  for (int n = 2; n <= 6; ++n) {
    auto next = farm.waitJob(farm.submit(rib, farm.dir() + "/out" + std::to_string(n)), 60s);
    ASSERT_TRUE(next);
    ASSERT_EQ(next->state(), "done") << framesText(*next);
  }
  EXPECT_EQ(inMemory(), afterOne) << "six finished jobs leave what one left";

  // From SQLite: the first job with its frames, every job in the list, fetch and control.
  auto again = farm.client().jobs(first->job_id());
  ASSERT_TRUE(again);
  ASSERT_EQ(again->jobs_size(), 1);
  const auto& old = again->jobs(0);
  EXPECT_EQ(old.state(), "done");
  EXPECT_EQ(old.frames_total(), 2);
  EXPECT_EQ(old.frames_done(), 2);
  EXPECT_EQ(old.tasks_done(), old.tasks_total());
  ASSERT_EQ(old.frames_size(), 2);
  EXPECT_EQ(old.frames(1).state(), "done");
  ASSERT_EQ(old.frames(1).files_size(), 1);
  EXPECT_EQ(old.frames(1).files(0), farm.dir() + "/out1/frame.0002.tif");
  auto all = farm.client().jobs(0);
  ASSERT_TRUE(all);
  ASSERT_EQ(all->jobs_size(), 6);
  for (const auto& j : all->jobs()) {
    EXPECT_EQ(j.state(), "done");
    EXPECT_EQ(j.frames_done(), 2) << "job " << j.job_id();
    EXPECT_EQ(j.frames_size(), 0) << "the list carries no frames";
  }
  auto fetched = farm.client().fetch(first->job_id());
  ASSERT_TRUE(fetched);
  EXPECT_EQ(fetched->error(), "");
  EXPECT_EQ(fetched->files_size(), 2);
  auto cancel = farm.client().control(first->job_id(), ribfarm::v1::JobControl::CANCEL);
  ASSERT_TRUE(cancel);
  EXPECT_EQ(cancel->error(), "job " + std::to_string(first->job_id()) + " is already done");
  auto none = farm.client().control(99, ribfarm::v1::JobControl::CANCEL);
  ASSERT_TRUE(none);
  EXPECT_EQ(none->error(), "no job 99");
}

TEST(Farm, TextureTravelsWithTheJob) {
  FarmHarness farm;
  farm.startCoordinator();
  farm.startWorker();
  // A texture: a frame ribrender made.
  ASSERT_TRUE(renderWithRibrender(farm.writeFile("paint/source.rib", animationRib(1, 32, 24, 1)), farm.dir() + "/maps"));
  fs::rename(farm.dir() + "/maps/frame.0001.tif", farm.dir() + "/maps/paint.tif");
  const std::string rib = farm.writeFile(
      "textured.rib",
      "Format 64 48 1\nDisplay \"textured.tif\" \"file\" \"rgb\"\nProjection \"perspective\" \"fov\" 45\n"
      "Translate 0 0 3\nWorldBegin\nLightSource \"ambientlight\" 1 \"intensity\" 1\n"
      "Surface \"paintedplastic\" \"string texturename\" \"maps/paint.tif\" \"float Ka\" 1\n"
      "Polygon \"P\" [-1 -1 0 1 -1 0 1 1 0 -1 1 0] \"st\" [0 0 1 0 1 1 0 1]\nWorldEnd\n");
  auto status = farm.waitJob(farm.submit(rib, farm.dir() + "/out"), 60s);
  ASSERT_TRUE(status);
  ASSERT_EQ(status->state(), "done") << framesText(*status);
  expectFramesMatchRibrender(rib, farm.dir() + "/out", farm.dir() + "/ref", 1);
  // Without its texture the square would be plain: the picture is not that.
  const std::string plain = farm.writeFile("plain/textured.rib", ribfarm::farm::readWholeFile(rib).value());
  ASSERT_TRUE(renderWithRibrender(plain, farm.dir() + "/plain-out"));
  EXPECT_NE(samePixels(farm.dir() + "/plain-out/textured.tif", farm.dir() + "/out/textured.tif"), "");
}

// Two jobs, one after the other on one worker, each with its own texture under the same name:
// each renders with its own, not with what the worker's texture system read for the first.
TEST(Farm, JobsWithTexturesOfOneNameEachRenderTheirOwn) {
  FarmHarness farm;
  farm.startCoordinator();
  farm.startWorker();
  const std::string textured =
      "Format 64 48 1\nDisplay \"textured.tif\" \"file\" \"rgb\"\nProjection \"perspective\" \"fov\" 45\n"
      "Translate 0 0 3\nWorldBegin\nLightSource \"ambientlight\" 1 \"intensity\" 1\n"
      "Surface \"paintedplastic\" \"string texturename\" \"maps/paint.tif\" \"float Ka\" 1\n"
      "Polygon \"P\" [-1 -1 0 1 -1 0 1 1 0 -1 1 0] \"st\" [0 0 1 0 1 1 0 1]\nWorldEnd\n";
  for (const char* job : {"red", "green"}) {
    const std::string color = std::string(job) == "red" ? "[1 0 0]" : "[0 1 0]";
    const std::string paint = farm.writeFile(std::string(job) + "/paint.rib",
                                             "Format 16 16 1\nDisplay \"paint.tif\" \"file\" \"rgb\"\nProjection \"orthographic\"\n"
                                             "WorldBegin\nTranslate 0 0 1\nColor " + color + "\nSurface \"constant\"\n"
                                             "Polygon \"P\" [-2 -2 0 2 -2 0 2 2 0 -2 2 0]\nWorldEnd\n");
    ASSERT_TRUE(renderWithRibrender(paint, farm.dir() + "/" + job + "/maps"));
    const std::string rib = farm.writeFile(std::string(job) + "/textured.rib", textured);
    auto status = farm.waitJob(farm.submit(rib, farm.dir() + "/" + job + "/out"), 60s);
    ASSERT_TRUE(status);
    ASSERT_EQ(status->state(), "done") << framesText(*status);
    expectFramesMatchRibrender(rib, farm.dir() + "/" + job + "/out", farm.dir() + "/" + job + "/ref", 1);
  }
  EXPECT_NE(samePixels(farm.dir() + "/red/out/textured.tif", farm.dir() + "/green/out/textured.tif"), "");
}

// A worker told to stop (SIGTERM) in the middle of a long render gives it up between buckets,
// says goodbye and exits, instead of finishing the frame first: well within the time the frame
// takes. The coordinator puts its task back at once, costing no attempt: with no retries
// allowed, another worker still renders the frame.
TEST(Farm, AStoppedWorkerGivesUpItsRenderSaysSoAndExits) {
  FarmHarness farm;
  farm.startCoordinator({"--retries", "0"});
  const pid_t worker = farm.startWorker(1);
  // About a minute of rendering on one thread under the sanitizers; a bucket, a fraction of a second.
  const std::string rib = farm.writeFile("long.rib", animationRib(1, 640, 480, 16));
  const std::string small = farm.writeFile("small.rib", animationRib(1, 640, 480, 1));
  const uint64_t job = farm.submit(rib, farm.dir() + "/out");
  ASSERT_TRUE(FarmHarness::waitFor([&] { return farm.runningTasksByWorker()[worker] > 0; }, 30s));
  std::this_thread::sleep_for(500ms);  // into the render
  ASSERT_EQ(kill(worker, SIGTERM), 0);
  int status = 0;
  ASSERT_TRUE(FarmHarness::waitFor([&] { return waitpid(worker, &status, WNOHANG) == worker; }, 10s))
      << "the worker was still rendering 10 s after SIGTERM";
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
  EXPECT_TRUE(FarmHarness::waitFor([&] { return farm.coordinatorLog().find(" left: stopping") != std::string::npos; }, 5s))
      << farm.coordinatorLog();
  // Past the heartbeats' expiry, after which a silent worker's task would have failed (its one
  // attempt spent): the task waits for a worker instead, and the job runs on.
  std::this_thread::sleep_for(4s);
  EXPECT_EQ(farm.coordinatorLog().find("lost: no heartbeat"), std::string::npos) << farm.coordinatorLog();
  auto list = farm.client().jobs(job);
  ASSERT_TRUE(list && list->jobs_size() == 1);
  EXPECT_NE(list->jobs(0).state(), "failed") << framesText(list->jobs(0));
  // The farm goes on: the long job cancelled, a new worker renders a short one.
  farm.client().control(job, ribfarm::v1::JobControl::CANCEL);
  farm.startWorker(2);
  auto done = farm.waitJob(farm.submit(small, farm.dir() + "/small"), 120s);
  ASSERT_TRUE(done);
  EXPECT_EQ(done->state(), "done") << framesText(*done);
}

TEST(Farm, WorkerKilledMidTaskFramesStillComplete) {
  FarmHarness farm;
  farm.startCoordinator();
  pid_t victim = farm.startWorker();
  const std::string rib = farm.writeFile("anim.rib", animationRib(4, 160, 120, 4));
  uint64_t job = farm.submit(rib, farm.dir() + "/out");
  // The only worker holds a task; a second joins, then the first dies mid-task.
  ASSERT_TRUE(FarmHarness::waitFor([&] { return farm.runningTasksByWorker()[victim] > 0; }, 30s));
  farm.startWorker();
  kill(victim, SIGKILL);
  auto status = farm.waitJob(job, 120s);
  ASSERT_TRUE(status);
  ASSERT_EQ(status->state(), "done") << framesText(*status);
  // The job may end first (the other worker re-runs the dead one's task once nothing else is
  // left); the coordinator gives up on the dead worker within its three heartbeats anyway.
  EXPECT_TRUE(FarmHarness::waitFor([&] { return farm.coordinatorLog().find("lost: no heartbeat") != std::string::npos; }, 30s));
  expectFramesMatchRibrender(rib, farm.dir() + "/out", farm.dir() + "/ref", 4);
}

TEST(Farm, StoppedWorkerLateResultIsRejected) {
  FarmHarness farm;
  farm.startCoordinator();
  pid_t stopped = farm.startWorker();
  const std::string rib = farm.writeFile("anim.rib", animationRib(3, 160, 120, 4));
  uint64_t job = farm.submit(rib, farm.dir() + "/out");
  // Stopped while rendering, not merely leased: an offer it has not read yet, or a task still
  // waiting for its blobs, is dropped when it reconnects, and then no late result comes. The
  // task's sandbox appears as its blobs are in and the render thread takes it.
  const std::string sandboxes = farm.dir() + "/worker-0/tasks-" + std::to_string(stopped);
  ASSERT_TRUE(FarmHarness::waitFor(
      [&] {
        std::error_code ec;
        return farm.runningTasksByWorker()[stopped] > 0 && !fs::is_empty(sandboxes, ec) && !ec;
      },
      30s));
  kill(stopped, SIGSTOP);
  farm.startWorker();
  // Past its lease: the coordinator gives up on the stopped worker and its task runs elsewhere.
  ASSERT_TRUE(FarmHarness::waitFor([&] { return farm.coordinatorLog().find("lost: no heartbeat") != std::string::npos; }, 30s));
  kill(stopped, SIGCONT);
  auto status = farm.waitJob(job, 120s);
  ASSERT_TRUE(status);
  ASSERT_EQ(status->state(), "done") << framesText(*status);
  // The resumed worker finishes its stale render; the coordinator throws that result away.
  EXPECT_TRUE(FarmHarness::waitFor([&] { return farm.coordinatorLog().find("rejected a result") != std::string::npos; }, 30s))
      << farm.coordinatorLog();
  expectFramesMatchRibrender(rib, farm.dir() + "/out", farm.dir() + "/ref", 3);
}

namespace {

// A coordinator killed after a frame is done and started again on the same state finishes
// the job without rendering that frame again.
void expectRestartKeepsFinishedFrames(FarmHarness& farm) {
  pid_t coordinator = farm.startCoordinator();
  farm.startWorker();
  const std::string rib = farm.writeFile("anim.rib", animationRib(5, 160, 120, 3));
  uint64_t job = farm.submit(rib, farm.dir() + "/out");
  const std::string first = farm.dir() + "/out/frame.0001.tif";
  // Finished means recorded: a frame file renamed into place just before a kill, but not yet
  // committed as done, is rightly rendered again after the restart.
  ASSERT_TRUE(FarmHarness::waitFor(
      [&] {
        auto s = farm.jobStatus(job);
        return s && s->frames_done() >= 1 && fs::exists(first);
      },
      60s));
  struct stat before{};
  ASSERT_EQ(stat(first.c_str(), &before), 0);
  FarmHarness::killNow(coordinator);
  farm.startCoordinator();
  auto status = farm.waitJob(job, 120s);
  ASSERT_TRUE(status);
  ASSERT_EQ(status->state(), "done") << framesText(*status);
  EXPECT_EQ(status->frames_done(), 5);
  // The frame finished before the kill was not rendered or written again.
  struct stat after{};
  ASSERT_EQ(stat(first.c_str(), &after), 0);
  EXPECT_EQ(after.st_ino, before.st_ino);
  EXPECT_EQ(after.st_mtim.tv_nsec, before.st_mtim.tv_nsec);
  EXPECT_NE(farm.coordinatorLog().find("restored 1 unfinished job(s)"), std::string::npos) << farm.coordinatorLog();
  expectFramesMatchRibrender(rib, farm.dir() + "/out", farm.dir() + "/ref", 5);
}

}  // namespace

TEST(Farm, CoordinatorKilledAndRestartedKeepsFinishedFrames) {
  FarmHarness farm;
  expectRestartKeepsFinishedFrames(farm);
}

// The same with the state on PostgreSQL: the restarted coordinator finds it in the database.
TEST(Farm, OnPostgresqlACoordinatorKilledAndRestartedKeepsFinishedFrames) {
#ifdef RIBFARM_POSTGRESQL
  RIBFARM_POSTGRES_OR_SKIP(server);
  const std::string database = server->createDatabase();
  ASSERT_FALSE(database.empty());
  FarmHarness farm;
  farm.useStateDatabase(database);
  expectRestartKeepsFinishedFrames(farm);
  EXPECT_NE(farm.coordinatorLog().find("state in postgresql://ribfarm@"), std::string::npos) << farm.coordinatorLog();
  EXPECT_FALSE(fs::exists(farm.dir() + "/state/state.sqlite"));
  EXPECT_TRUE(fs::exists(farm.dir() + "/state/blobs"));
#else
  GTEST_SKIP() << "built without PostgreSQL support (no libpq)";
#endif
}

// A job's clock stops at its end; a cancelled job says so, and its frames that never ran
// are cancelled rather than pending for ever.
TEST(Farm, EndedJobsClocksStopAndCancelledFramesSaySo) {
  FarmHarness farm;
  farm.startCoordinator();
  const std::string rib = farm.writeFile("anim.rib", animationRib(3, 32, 24, 1));
  const uint64_t queued = farm.submit(rib, farm.dir() + "/queued");  // no worker yet: nothing starts
  ASSERT_NE(queued, 0u);
  auto cancel = farm.client().control(queued, ribfarm::v1::JobControl::CANCEL);
  ASSERT_TRUE(cancel);
  EXPECT_TRUE(cancel->ok()) << cancel->error();

  farm.startWorker();
  ASSERT_TRUE(farm.waitWorkers(1, 30s));
  const uint64_t done = farm.submit(rib, farm.dir() + "/done");
  auto finished = farm.waitJob(done, 60s);
  ASSERT_TRUE(finished);
  ASSERT_EQ(finished->state(), "done") << framesText(*finished);

  auto cancelled = farm.jobStatus(queued);
  ASSERT_TRUE(cancelled);
  EXPECT_EQ(cancelled->state(), "cancelled");
  EXPECT_EQ(cancelled->error(), "");
  ASSERT_EQ(cancelled->frames_size(), 3);
  for (const auto& f : cancelled->frames()) EXPECT_EQ(f.state(), "cancelled") << framesText(*cancelled);

  std::this_thread::sleep_for(2100ms);  // the clock counts whole seconds
  EXPECT_EQ(farm.jobStatus(done)->seconds(), finished->seconds());
  EXPECT_EQ(farm.jobStatus(queued)->seconds(), cancelled->seconds());
}

// A control request without an action (proto3 sends no field for 0) is refused and leaves the
// job as it was: before ACTION_UNSPECIFIED, 0 was CANCEL and such a request cancelled it.
TEST(Farm, AJobControlWithoutAnActionIsRefusedAndCancelsNothing) {
  FarmHarness farm;
  farm.startCoordinator();
  const std::string rib = farm.writeFile("anim.rib", animationRib(2, 32, 24, 1));
  const uint64_t job = farm.submit(rib, farm.dir() + "/out");  // no worker: it stays queued
  ASSERT_NE(job, 0u);
  const std::string id = std::to_string(job);

  auto unset = farm.client().control(job, ribfarm::v1::JobControl::ACTION_UNSPECIFIED);
  ASSERT_TRUE(unset);
  EXPECT_FALSE(unset->ok());
  EXPECT_EQ(unset->error(), "job " + id + ": the request names no action (cancel, pause, resume, retry a frame, set the priority)");
  auto unknown = farm.client().control(job, static_cast<ribfarm::v1::JobControl::Action>(7));
  ASSERT_TRUE(unknown);
  EXPECT_FALSE(unknown->ok());
  EXPECT_EQ(unknown->error(), "job " + id + ": unknown action 7");

  auto status = farm.jobStatus(job);
  ASSERT_TRUE(status);
  EXPECT_EQ(status->state(), "queued");
  ASSERT_EQ(status->frames_size(), 2);
  for (const auto& f : status->frames()) EXPECT_EQ(f.state(), "pending") << framesText(*status);
  farm.startWorker();  // and it still runs to its end
  auto finished = farm.waitJob(job, 60s);
  ASSERT_TRUE(finished);
  EXPECT_EQ(finished->state(), "done") << framesText(*finished);
}

// A frame that misses an archive it reads fails, as ribrender exits 1 for it, rather than
// ending done with the archive's geometry missing.
TEST(Farm, FrameMissingAnArchiveFailsAsInRibrender) {
  FarmHarness farm;
  farm.startCoordinator({"--retries", "0"});
  farm.startWorker();
  ASSERT_TRUE(farm.waitWorkers(1, 30s));
  const std::string rib = farm.writeFile("scene.rib", "FrameBegin 1\nFormat 32 24 1\nDisplay \"f.tif\" \"file\" \"rgba\"\n"
                                                      "WorldBegin\nReadArchive \"city.rib\"\nWorldEnd\nFrameEnd\n");
  const uint64_t job = farm.submit(rib, farm.dir() + "/out");
  ASSERT_NE(job, 0u);
  auto status = farm.waitJob(job, 60s);
  ASSERT_TRUE(status);
  EXPECT_EQ(status->state(), "failed") << framesText(*status);
  EXPECT_NE(status->error().find("ReadArchive: cannot find archive \"city.rib\""), std::string::npos) << status->error();
  EXPECT_FALSE(fs::exists(farm.dir() + "/out/f.tif"));
}

// `ribfarm submit --retries 0` asks for no retries (0 is not "the default"), while a client
// that leaves retries unset still gets the coordinator's --retries.
TEST(Farm, RetriesZeroFailsAJobAfterOneAttempt) {
  FarmHarness farm;
  farm.startCoordinator({"--retries", "1"});
  farm.startWorker();
  ASSERT_TRUE(farm.waitWorkers(1, 30s));
  const std::string rib = farm.writeFile("scene.rib", "FrameBegin 1\nFormat 32 24 1\nDisplay \"f.tif\" \"file\" \"rgba\"\n"
                                                      "WorldBegin\nReadArchive \"city.rib\"\nWorldEnd\nFrameEnd\n");
  std::string output;
  ASSERT_EQ(runProgram({RIBFARM_BIN, "-c", farm.endpoint(), "submit", rib, "--out", farm.dir() + "/out", "--retries", "0",
                        "--wait"},
                       output),
            1)
      << output;
  auto noRetries = farm.waitJob(1, 60s);
  ASSERT_TRUE(noRetries);
  EXPECT_EQ(noRetries->state(), "failed") << framesText(*noRetries);
  ASSERT_EQ(noRetries->frames_size(), 1) << framesText(*noRetries);
  EXPECT_EQ(noRetries->frames(0).errors_size(), 1) << framesText(*noRetries);

  auto unset = farm.waitJob(farm.submit(rib, farm.dir() + "/out2"), 60s);
  ASSERT_TRUE(unset);
  EXPECT_EQ(unset->state(), "failed") << framesText(*unset);
  ASSERT_EQ(unset->frames_size(), 1) << framesText(*unset);
  EXPECT_EQ(unset->frames(0).errors_size(), 2) << framesText(*unset);
}

TEST(Farm, ShaderSourceTravelsWithTheJob) {
  FarmHarness farm;
  farm.startCoordinator();
  farm.startWorker();
  // A shading-language shader beside the RIB, on a relative search path, with an include.
  farm.writeFile("looks/tint.h", "#define TINT color(0.25, 0.5, 1)\n");
  farm.writeFile("looks/tint.sl", "#include \"tint.h\"\nsurface tint() { Oi = Os; Ci = Os * TINT; }\n");
  const std::string rib = farm.writeFile(
      "tinted.rib",
      "Option \"searchpath\" \"shader\" [\"looks:@\"]\nFormat 32 24 1\nDisplay \"tinted.tif\" \"file\" \"rgb\"\n"
      "Projection \"orthographic\"\nWorldBegin\nSurface \"tint\"\nTranslate 0 0 3\n"
      "Polygon \"P\" [-2 -2 0 2 -2 0 2 2 0 -2 2 0]\nWorldEnd\n");
  auto status = farm.waitJob(farm.submit(rib, farm.dir() + "/out"), 60s);
  ASSERT_TRUE(status);
  ASSERT_EQ(status->state(), "done") << framesText(*status);
  expectFramesMatchRibrender(rib, farm.dir() + "/out", farm.dir() + "/ref", 1);
  // Without its shader the square would be defaultsurface's grey: the picture is the tint.
  const std::string alone = farm.writeFile("alone/tinted.rib", ribfarm::farm::readWholeFile(rib).value());
  ASSERT_TRUE(renderWithRibrender(alone, farm.dir() + "/alone-out"));
  EXPECT_NE(samePixels(farm.dir() + "/alone-out/tinted.tif", farm.dir() + "/out/tinted.tif"), "");
}

// A worker renders a frame cut out of the submitted RIB; what it says about the frame names
// the submitted file and its lines (the cut frame carries ##ribfarm-source markers), not
// "frame 2:" and the cut frame's own line numbers.
TEST(Farm, DiagnosticsNameTheSubmittedFileAndLine) {
  FarmHarness farm;
  farm.startCoordinator({"--retries", "0"});
  farm.startWorker();
  ASSERT_TRUE(farm.waitWorkers(1, 30s));
  const std::string frames = "Format 32 24 1\nDisplay \"f.tif\" \"file\" \"rgba\"\n"   // lines 1-2
                             "FrameBegin 1\nWorldBegin\nSphere 1 -1 1 360\nWorldEnd\nFrameEnd\n"  // 3-7
                             "FrameBegin 2\nWorldBegin\n\n# the shader nobody wrote\n"  // 8-11
                             "Surface \"nosuchshader\"\n";                              // 12
  const std::string warned = farm.writeFile("warned.rib", frames + "Sphere 1 -1 1 360\nWorldEnd\nFrameEnd\n");
  const uint64_t job = farm.submit(warned, farm.dir() + "/out");
  ASSERT_NE(job, 0u);
  auto status = farm.waitJob(job, 60s);
  ASSERT_TRUE(status);
  EXPECT_EQ(status->state(), "done") << framesText(*status);
  ASSERT_EQ(status->frames_size(), 2) << framesText(*status);
  EXPECT_NE(framesText(*status).find(warned + ":12: Surface: warning: unknown surface shader \"nosuchshader\""),
            std::string::npos)
      << framesText(*status);
  EXPECT_EQ(framesText(*status).find("frame 2:"), std::string::npos) << framesText(*status);

  const std::string failing = farm.writeFile("failing.rib", frames + "ReadArchive \"city.rib\"\nWorldEnd\nFrameEnd\n");
  const uint64_t second = farm.submit(failing, farm.dir() + "/out2");
  ASSERT_NE(second, 0u);
  status = farm.waitJob(second, 60s);
  ASSERT_TRUE(status);
  EXPECT_EQ(status->state(), "failed") << framesText(*status);
  EXPECT_NE(status->error().find(failing + ":13: ReadArchive: cannot find archive \"city.rib\""), std::string::npos)
      << status->error();
}

// Each bucket task of a frame renders the frame's whole RIB and says its warnings again;
// the job's status says each once a frame.
TEST(Farm, WarningsAreReportedOncePerFrameNotPerBucket) {
  FarmHarness farm;
  farm.startCoordinator();
  farm.startWorker();
  ASSERT_TRUE(farm.waitWorkers(1, 30s));
  std::string text = "Format 32 24 1\nDisplay \"f.#.tif\" \"file\" \"rgba\"\n";
  for (int f = 1; f <= 2; ++f)
    text += "FrameBegin " + std::to_string(f) + "\nWorldBegin\nSurface \"nosuchshader\"\nSphere 1 -1 1 360\nWorldEnd\nFrameEnd\n";
  const uint64_t job = farm.submit(farm.writeFile("buckets.rib", text), farm.dir() + "/out", "2x2");
  ASSERT_NE(job, 0u);
  auto status = farm.waitJob(job, 60s);
  ASSERT_TRUE(status);
  EXPECT_EQ(status->state(), "done") << framesText(*status);
  ASSERT_EQ(status->frames_size(), 2);
  for (const auto& frame : status->frames()) {
    EXPECT_EQ(frame.tasks(), 4);
    int said = 0;
    for (const std::string& e : frame.errors())
      for (size_t at = e.find("unknown surface shader"); at != std::string::npos; at = e.find("unknown surface shader", at + 1))
        ++said;
    EXPECT_EQ(said, 1) << framesText(*status);
  }
}

// A worker reads nothing from its own disk but the job's files: a texture named in a shipped
// shader's code by an absolute path is refused on the worker, naming it.
TEST(Farm, AShippedShaderCannotReadTheWorkersOwnFiles) {
  FarmHarness farm;
  farm.startCoordinator({"--retries", "0"});
  farm.startWorker();
  const std::string secret = farm.dir() + "/secret.tif";
  ASSERT_TRUE(renderWithRibrender(farm.writeFile("secretsource/s.rib", animationRib(1, 8, 8, 1)), farm.dir() + "/made"));
  fs::rename(farm.dir() + "/made/frame.0001.tif", secret);
  farm.writeFile("looks/peek.sl", "surface peek() { Oi = Os; Ci = color texture(\"" + secret + "\"); }\n");
  const std::string rib = farm.writeFile(
      "peek.rib", "Option \"searchpath\" \"shader\" [\"looks:@\"]\nFormat 8 8 1\nDisplay \"peek.tif\" \"file\" \"rgb\"\n"
                  "WorldBegin\nSurface \"peek\"\nTranslate 0 0 3\nPolygon \"P\" [-2 -2 0 2 -2 0 2 2 0 -2 2 0]\nWorldEnd\n");
  auto status = farm.waitJob(farm.submit(rib, farm.dir() + "/out"), 60s);
  ASSERT_TRUE(status);
  EXPECT_NE(framesText(*status).find("texture \"" + secret + "\" is outside the job (absolute or with \"..\"); not read"),
            std::string::npos)
      << framesText(*status);
}
