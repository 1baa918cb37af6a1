// The verdict on a recording: does the bag hold every message the producing nodes say they
// published? ROS-free, so that it is tested without a master (test_record_check).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace wallfollow_rl
{

// What one node reported (RecordCounts).
struct ProducerCounts
{
  std::string node;
  std::uint64_t steps = 0;
  bool final = false;
  std::map<std::string, std::uint64_t> published;  // resolved topic -> messages
};

// Messages in the bag: topic -> publishing node -> count.
using ReceivedCounts = std::map<std::string, std::map<std::string, std::uint64_t>>;

struct RecordingVerdict
{
  bool complete = false;
  std::string report;  // one line: the counts (received/published) per node and topic
};

// True when the bag holds at least `published` messages of every recorded topic of `p` from `p`
// (a latched message received on connection may add one). Topics not in `recorded` are skipped.
bool producerSettled(const ProducerCounts& p, const ReceivedCounts& received, const std::vector<std::string>& recorded);

// Complete when every producer sent its final counts and is settled. The report names, per node,
// its steps and "topic received/published" (a shortfall marked "MISSING n"), then the recorded
// topics no producer counted ("topic n").
RecordingVerdict checkRecording(const std::vector<ProducerCounts>& producers, const ReceivedCounts& received,
                                const std::vector<std::string>& recorded);

}  // namespace wallfollow_rl
