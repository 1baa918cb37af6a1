// One way for every node to read its private (~) parameters: each read names the parameter once,
// and refuseUnknown() then names, as an error, any parameter under the node's namespace that no
// read asked for (a misspelt `~scan_rat` would otherwise be ignored without a word); the node
// then exits instead of running with a setting it does not have.
#pragma once

#include <ros/ros.h>

#include <set>
#include <string>
#include <vector>

namespace wallfollow_rl
{

class PrivateParams
{
public:
  explicit PrivateParams(const ros::NodeHandle& pnh) : pnh_(pnh) {}

  // `value` keeps its current value (the default) when the parameter is not set.
  template <class T>
  void get(const std::string& name, T& value)
  {
    known_.insert(name);
    pnh_.param(name, value, value);
  }
  template <class T>
  void get(const std::string& name, T& value, const T& fallback)
  {
    known_.insert(name);
    pnh_.param(name, value, fallback);
  }
  // True when the parameter is set (it then counts as known), with its value in `value`.
  template <class T>
  bool getIfSet(const std::string& name, T& value)
  {
    known_.insert(name);
    return pnh_.getParam(name, value);
  }

  // The names read so far.
  const std::set<std::string>& known() const
  {
    return known_;
  }

  // Logs an error naming each parameter under the node's namespace that was never read; false
  // when there was one.
  bool refuseUnknown(const char* log_name) const
  {
    std::vector<std::string> names;
    if (!ros::param::getParamNames(names))
    {
      return true;
    }
    const std::string prefix = pnh_.getNamespace() + "/";
    std::set<std::string> unknown;
    for (const std::string& name : names)
    {
      if (name.compare(0, prefix.size(), prefix) != 0)
      {
        continue;
      }
      const std::string key = name.substr(prefix.size(), name.find('/', prefix.size()) - prefix.size());
      if (known_.count(key) == 0)
      {
        unknown.insert(key);
      }
    }
    for (const std::string& key : unknown)
    {
      ROS_ERROR_STREAM_NAMED(log_name, "parameter " << prefix << key << " is not one of this node's "
                                                    << "(docs/nodes.md lists them): a misspelt setting would be ignored");
    }
    return unknown.empty();
  }

private:
  ros::NodeHandle pnh_;
  std::set<std::string> known_;
};

}  // namespace wallfollow_rl
