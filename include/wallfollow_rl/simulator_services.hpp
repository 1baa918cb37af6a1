// The simulator's services live in its own namespace (~reset, ~pause, ~resume): a client finds
// them under the node name sim.launch gives the simulator, `simulator`, in the client's namespace.
// (Before: reset, pause and resume beside the topics; docs/nodes.md, "Changed names".)
#pragma once

#include <string>

namespace wallfollow_rl
{

constexpr const char* kSimulatorNodeName = "simulator";

// "simulator/reset" for "reset": relative, so a <group ns> keeps each simulator with its clients.
inline std::string simulatorService(const std::string& name)
{
  return std::string(kSimulatorNodeName) + "/" + name;
}

}  // namespace wallfollow_rl
