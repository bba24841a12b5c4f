// Stream intake without sockets or clocks: a raw RIB stream's pieces become frames as they
// arrive, frames stay held until their turn commits and come back in order when it is rolled
// back, an ended stream leaves once committed, and its sender's answer says what happened.
#include <gtest/gtest.h>

#include "server/StreamIntake.h"

using namespace ribfarm::server;

namespace {

const std::string kHeader = "Format 32 24 1\nDisplay \"f.tif\" \"file\" \"rgba\"\n";

std::string frame(int number) {
  return "FrameBegin " + std::to_string(number) + "\nWorldBegin\nSphere 1 -1 1 360\nWorldEnd\nFrameEnd\n";
}

RawRibStream piece(uint64_t id, std::string rib, bool ended = false, std::string error = {}) {
  RawRibStream p;
  p.id = id;
  p.peer = "10.0.0.7:5000";
  p.rib = std::move(rib);
  p.ended = ended;
  p.error = std::move(error);
  return p;
}

std::vector<RawRibStream> pieces(RawRibStream p) {
  std::vector<RawRibStream> v;
  v.push_back(std::move(p));
  return v;
}

std::vector<int> numbers(const std::vector<IntakeFrame>& frames) {
  std::vector<int> n;
  for (const IntakeFrame& f : frames) n.push_back(f.number);
  return n;
}

}  // namespace

TEST(StreamIntake, FramesArriveAsTheStreamDoes) {
  StreamIntake intake{JobLimits{}};
  // Frame 1 is whole once the request after its FrameEnd has begun.
  EXPECT_TRUE(intake.take(pieces(piece(4, kHeader + frame(1) + "FrameBegin 2\n"))).empty());
  OpenStream& open = intake.streams().at(4);
  EXPECT_EQ(open.sourceName, "<stream 10.0.0.7:5000>");
  EXPECT_EQ(numbers(open.unstored), std::vector<int>{1});
  EXPECT_FALSE(open.end);
  intake.take(pieces(piece(4, "WorldBegin\nSphere 1 -1 1 360\nWorldEnd\nFrameEnd\n", true)));
  EXPECT_EQ(numbers(open.unstored), (std::vector<int>{1, 2}));
  ASSERT_TRUE(open.end);
  EXPECT_TRUE(open.end->ended);
  EXPECT_EQ(open.intake->error(), "");
}

TEST(StreamIntake, AStreamCutShortIsLoggedAndEnds) {
  StreamIntake intake{JobLimits{}};
  intake.take(pieces(piece(1, kHeader + frame(1) + "FrameBegin 2\nWorldBegin\n")));
  const auto logs = intake.take(pieces(piece(1, "", true, "limit --max-rib-bytes: over 10 bytes")));
  EXPECT_EQ(logs, std::vector<std::string>{"RIB stream from 10.0.0.7:5000: limit --max-rib-bytes: over 10 bytes"});
  OpenStream& open = intake.streams().at(1);
  ASSERT_TRUE(open.end);
  EXPECT_EQ(open.end->error, "limit --max-rib-bytes: over 10 bytes");
  EXPECT_EQ(numbers(open.unstored), std::vector<int>{1}) << "the frame still open is not read";
}

TEST(StreamIntake, StoredFramesAreHeldUntilTheCommitAndAnEndedStreamLeavesThen) {
  StreamIntake intake{JobLimits{}};
  intake.take(pieces(piece(2, kHeader + frame(1) + frame(2), true)));
  OpenStream& open = intake.streams().at(2);
  open.job = 9;
  open.stored();
  EXPECT_TRUE(open.unstored.empty());
  EXPECT_EQ(numbers(open.storing), (std::vector<int>{1, 2}));
  EXPECT_TRUE(intake.feeds(9));
  EXPECT_FALSE(intake.feeds(8));
  EXPECT_TRUE(intake.committed().empty()) << "its end was not recorded";
  EXPECT_TRUE(intake.streams().at(2).storing.empty());
  intake.streams().at(2).ending = true;
  EXPECT_TRUE(intake.streams().at(2).waiting(0));
  const auto ended = intake.committed();
  ASSERT_EQ(ended.size(), 1u);
  EXPECT_EQ(ended[0].job, 9u);
  EXPECT_TRUE(ended[0].end.ended);
  EXPECT_TRUE(intake.streams().empty());
  EXPECT_FALSE(intake.feeds(9));
}

TEST(StreamIntake, ARolledBackTurnStoresItsFramesAgainInOrder) {
  StreamIntake intake{JobLimits{}};
  intake.take(pieces(piece(1, kHeader + frame(1) + frame(2) + "FrameBegin 3\n")));
  intake.take(pieces(piece(2, kHeader + frame(5) + "FrameBegin 6\n")));
  OpenStream& kept = intake.streams().at(1);
  OpenStream& lost = intake.streams().at(2);
  kept.job = 3;
  kept.stored();
  intake.take(pieces(piece(1, "WorldBegin\nWorldEnd\nFrameEnd\n", true)));  // frame 3, not yet stored
  kept.ending = true;
  lost.job = 4;  // its job's creation is rolled back
  lost.stored();

  intake.rolledBack([](JobId job) { return job == 3; }, 100);
  EXPECT_EQ(numbers(kept.unstored), (std::vector<int>{1, 2, 3}));
  EXPECT_TRUE(kept.storing.empty());
  EXPECT_FALSE(kept.ending);
  EXPECT_EQ(kept.job, 3u);
  EXPECT_FALSE(kept.waiting(50));
  EXPECT_EQ(numbers(lost.unstored), std::vector<int>{5});
  EXPECT_EQ(lost.job, 0u) << "it makes a new job";
  EXPECT_TRUE(lost.waiting(99.5)) << "not on every turn";
  EXPECT_FALSE(lost.waiting(100));
}

TEST(StreamIntake, TheSenderHearsItsJobOrWhyItWasCut) {
  EndedStream ended;
  ended.job = 12;
  ended.end.ended = true;
  EXPECT_EQ(streamAnswer(ended, ""), "job 12 submitted");
  EXPECT_EQ(streamAnswer(ended, "frame 2: limit --max-resolution"), "job 12 failed: frame 2: limit --max-resolution");
  ended.end.error = "idle for 30 s";
  EXPECT_EQ(streamAnswer(ended, "frame 2: limit --max-resolution"), "error: idle for 30 s");
}
