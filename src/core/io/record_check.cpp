#include "wallfollow_rl/record_check.hpp"

#include <algorithm>
#include <set>
#include <sstream>

namespace wallfollow_rl
{
namespace
{
std::uint64_t receivedFrom(const ReceivedCounts& received, const std::string& topic, const std::string& node)
{
  const auto t = received.find(topic);
  if (t == received.end())
  {
    return 0;
  }
  const auto n = t->second.find(node);
  return n == t->second.end() ? 0 : n->second;
}

bool isRecorded(const std::vector<std::string>& recorded, const std::string& topic)
{
  return std::find(recorded.begin(), recorded.end(), topic) != recorded.end();
}
}  // namespace

bool producerSettled(const ProducerCounts& p, const ReceivedCounts& received, const std::vector<std::string>& recorded)
{
  for (const auto& [topic, count] : p.published)
  {
    if (isRecorded(recorded, topic) && receivedFrom(received, topic, p.node) < count)
    {
      return false;
    }
  }
  return true;
}

RecordingVerdict checkRecording(const std::vector<ProducerCounts>& producers, const ReceivedCounts& received,
                                const std::vector<std::string>& recorded)
{
  RecordingVerdict v;
  v.complete = true;
  std::ostringstream out;
  std::set<std::string> counted;
  for (const ProducerCounts& p : producers)
  {
    out << (counted.empty() ? "" : "; ") << p.node << " " << p.steps << " steps:";
    if (!p.final)
    {
      out << " NO FINAL COUNTS (the node ended without reporting)";
      v.complete = false;
    }
    for (const auto& [topic, count] : p.published)
    {
      if (!isRecorded(recorded, topic))
      {
        continue;
      }
      counted.insert(topic);
      const std::uint64_t got = receivedFrom(received, topic, p.node);
      out << " " << topic << " " << got << "/" << count;
      if (got < count)
      {
        out << " MISSING " << (count - got);
        v.complete = false;
      }
    }
    if (counted.empty())
    {
      counted.insert("");  // separator only
    }
  }
  std::ostringstream others;
  for (const std::string& topic : recorded)
  {
    if (counted.count(topic) > 0)
    {
      continue;
    }
    std::uint64_t n = 0;
    const auto t = received.find(topic);
    if (t != received.end())
    {
      for (const auto& [node, count] : t->second)
        n += count;
    }
    others << " " << topic << " " << n;
  }
  if (!others.str().empty())
  {
    out << (producers.empty() ? "" : "; ") << "not counted by a producer:" << others.str();
  }
  v.report = out.str();
  return v;
}

}  // namespace wallfollow_rl
