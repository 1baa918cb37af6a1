#include "wallfollow_rl/loop_group.hpp"

#include <condition_variable>
#include <exception>
#include <map>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace wallfollow_rl
{
namespace
{
// How long each pass may wait after a round in which every member was idle: the most a message
// to one member waits while the thread waits on another's queue (only when nothing else happens).
const ros::WallDuration kIdleWait(0.001);

struct Member
{
  explicit Member(const LoopPassFunction& p) : pass(p) {}
  const LoopPassFunction& pass;
  bool done = false;
  std::exception_ptr error;
};

struct Group
{
  std::mutex mutex;
  std::condition_variable left;  // a member's loop ended
  std::vector<Member*> joining;  // taken by the thread between rounds
  bool serving = false;          // the thread runs
};

std::mutex registry_mutex;

// Never destroyed: a group's thread may still be leaving when static objects are.
std::map<std::string, std::shared_ptr<Group>>& registry()
{
  static auto* groups = new std::map<std::string, std::shared_ptr<Group>>();
  return *groups;
}

void serve(const std::shared_ptr<Group>& group)
{
  std::vector<Member*> members;
  bool busy = true;
  for (;;)
  {
    {
      std::lock_guard<std::mutex> lock(group->mutex);
      if (!group->joining.empty())
      {
        members.insert(members.end(), group->joining.begin(), group->joining.end());
        group->joining.clear();
        busy = true;
      }
      if (members.empty())
      {
        group->serving = false;
        return;
      }
    }
    const ros::WallDuration wait = busy ? ros::WallDuration(0) : kIdleWait;
    busy = false;
    for (auto it = members.begin(); it != members.end();)
    {
      Member& m = **it;
      LoopPass result = LoopPass::kDone;
      try
      {
        result = m.pass(wait);
      }
      catch (...)
      {
        m.error = std::current_exception();
      }
      if (result != LoopPass::kDone)
      {
        busy = busy || result == LoopPass::kBusy;
        ++it;
        continue;
      }
      it = members.erase(it);
      busy = true;
      {
        std::lock_guard<std::mutex> lock(group->mutex);
        m.done = true;  // `m` belongs to its caller from here on
      }
      group->left.notify_all();
    }
  }
}

}  // namespace

void runInLoopGroup(const std::string& name, const LoopPassFunction& pass)
{
  std::shared_ptr<Group> group;
  {
    std::lock_guard<std::mutex> lock(registry_mutex);
    std::shared_ptr<Group>& slot = registry()[name];
    if (!slot)
    {
      slot = std::make_shared<Group>();
    }
    group = slot;
  }
  Member member(pass);
  std::unique_lock<std::mutex> lock(group->mutex);
  group->joining.push_back(&member);
  if (!group->serving)
  {
    group->serving = true;
    std::thread(serve, group).detach();
  }
  group->left.wait(lock, [&member] { return member.done; });
  if (member.error)
  {
    std::rethrow_exception(member.error);
  }
}

}  // namespace wallfollow_rl
