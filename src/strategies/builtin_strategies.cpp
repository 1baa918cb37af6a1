#include "wallfollow_rl/builtin_strategies.hpp"

#include <algorithm>

namespace wallfollow_rl
{
namespace
{
struct Builtin
{
  const char* name;
  std::unique_ptr<UpdateStrategy> (*make)();
};

template <class T>
std::unique_ptr<UpdateStrategy> make()
{
  return std::make_unique<T>();
}

// { "q_learning", &make<wallfollow_rl::QLearning> }, ... in the order of strategies_plugins.xml.
const Builtin kBuiltins[] = {
#include BUILTIN_STRATEGY_TABLE  // generated from strategies_plugins.xml (CMakeLists.txt)
};
}  // namespace

const std::vector<std::string>& builtinStrategyNames()
{
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const Builtin& b : kBuiltins)
    {
      n.emplace_back(b.name);
    }
    return n;
  }();
  return names;
}

std::unique_ptr<UpdateStrategy> createBuiltinStrategy(const std::string& name)
{
  for (const Builtin& b : kBuiltins)
  {
    if (name == b.name)
    {
      return b.make();
    }
  }
  return nullptr;
}

BuiltinStrategyLoader::BuiltinStrategyLoader(std::string why) : why_(std::move(why)) {}

std::vector<std::string> BuiltinStrategyLoader::names() const
{
  std::vector<std::string> n = builtinStrategyNames();
  std::sort(n.begin(), n.end());
  return n;
}

std::shared_ptr<UpdateStrategy> BuiltinStrategyLoader::create(const std::string& name)
{
  std::shared_ptr<UpdateStrategy> s = createBuiltinStrategy(name);
  if (!s)
  {
    throw unknownName(name);
  }
  return s;
}

std::string BuiltinStrategyLoader::origin() const
{
  return "the built-in strategies" + (why_.empty() ? std::string() : " (" + why_ + ")");
}

}  // namespace wallfollow_rl
