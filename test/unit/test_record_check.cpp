// The verdict on a recording: complete only when the bag holds every message each producer
// reports having published.
#include <gtest/gtest.h>

#include "wallfollow_rl/record_check.hpp"

namespace wallfollow_rl
{
namespace
{
const std::vector<std::string> kRecorded{ "/scan", "/cmd_vel", "/transition" };

ProducerCounts simulator(std::uint64_t scans)
{
  ProducerCounts p;
  p.node = "/simulator";
  p.steps = 100;
  p.final = true;
  p.published = { { "/scan", scans }, { "/clock", 5000 } };  // /clock is not recorded: skipped
  return p;
}
}  // namespace

TEST(RecordCheck, EveryPublishedMessageInTheBagIsComplete)
{
  const ReceivedCounts got{ { "/scan", { { "/simulator", 103 } } } };
  const RecordingVerdict v = checkRecording({ simulator(103) }, got, kRecorded);
  EXPECT_TRUE(v.complete) << v.report;
  EXPECT_NE(v.report.find("/simulator 100 steps: /scan 103/103"), std::string::npos) << v.report;
  EXPECT_EQ(v.report.find("/clock"), std::string::npos) << v.report;
}

TEST(RecordCheck, OneScanShortIsIncompleteAndNamesTheShortfall)
{
  const ReceivedCounts got{ { "/scan", { { "/simulator", 102 } } } };
  const RecordingVerdict v = checkRecording({ simulator(103) }, got, kRecorded);
  EXPECT_FALSE(v.complete);
  EXPECT_NE(v.report.find("/scan 102/103 MISSING 1"), std::string::npos) << v.report;
  EXPECT_FALSE(producerSettled(simulator(103), got, kRecorded));
}

TEST(RecordCheck, MessagesFromAnotherNodeDoNotMakeUpForLostOnes)
{
  // 103 scans in the bag, but one came from a second publisher: the simulator's are short.
  const ReceivedCounts got{ { "/scan", { { "/simulator", 102 }, { "/rostopic_pub", 1 } } } };
  EXPECT_FALSE(checkRecording({ simulator(103) }, got, kRecorded).complete);
}

TEST(RecordCheck, ANodeWithoutFinalCountsMakesTheBagIncomplete)
{
  ProducerCounts learner;
  learner.node = "/learner";
  learner.published = { { "/cmd_vel", 0 }, { "/transition", 0 } };  // registered, never finished
  const ReceivedCounts got{ { "/scan", { { "/simulator", 103 } } } };
  const RecordingVerdict v = checkRecording({ simulator(103), learner }, got, kRecorded);
  EXPECT_FALSE(v.complete);
  EXPECT_NE(v.report.find("/learner 0 steps: NO FINAL COUNTS"), std::string::npos) << v.report;
}

TEST(RecordCheck, TopicsNoProducerCountsAreListedWithTheirMessages)
{
  // A latched message received on connection (the extra scan) is fine; cmd_vel has no producer.
  const ReceivedCounts got{ { "/scan", { { "/simulator", 104 } } }, { "/cmd_vel", { { "/pd_follower", 99 } } } };
  const RecordingVerdict v = checkRecording({ simulator(103) }, got, kRecorded);
  EXPECT_TRUE(v.complete) << v.report;
  EXPECT_NE(v.report.find("not counted by a producer: /cmd_vel 99 /transition 0"), std::string::npos) << v.report;
}

}  // namespace wallfollow_rl
