// Parameter plumbing of the learner node: the private parameter tree as YAML for the core parser.
#include <yaml-cpp/yaml.h>

#include <xmlrpcpp/XmlRpcValue.h>

#include "wallfollow_rl/learner_ros.hpp"
#include "wallfollow_rl/q_table.hpp"

namespace wallfollow_rl
{

YAML::Node xmlRpcToYaml(const XmlRpc::XmlRpcValue& value)
{
  // XmlRpcValue's accessors are non-const; it is copied so that the caller's tree stays untouched.
  XmlRpc::XmlRpcValue v = value;
  switch (v.getType())
  {
    case XmlRpc::XmlRpcValue::TypeBoolean:
      return YAML::Node(static_cast<bool>(v) ? "true" : "false");
    case XmlRpc::XmlRpcValue::TypeInt:
      return YAML::Node(std::to_string(static_cast<int>(v)));
    case XmlRpc::XmlRpcValue::TypeDouble:
      return YAML::Node(formatDouble(static_cast<double>(v)));
    case XmlRpc::XmlRpcValue::TypeString:
      return YAML::Node(static_cast<std::string>(v));
    case XmlRpc::XmlRpcValue::TypeArray: {
      YAML::Node list(YAML::NodeType::Sequence);
      for (int i = 0; i < v.size(); ++i)
      {
        list.push_back(xmlRpcToYaml(v[i]));
      }
      return list;
    }
    case XmlRpc::XmlRpcValue::TypeStruct: {
      YAML::Node map(YAML::NodeType::Map);
      for (auto it = v.begin(); it != v.end(); ++it)
      {
        map[it->first] = xmlRpcToYaml(it->second);
      }
      return map;
    }
    default:
      return YAML::Node();
  }
}

}  // namespace wallfollow_rl
