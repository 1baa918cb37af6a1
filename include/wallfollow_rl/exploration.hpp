// epsilon-greedy exploration with a softmax random branch (the paper's section III.J; docs/design.md, "Exploration").
// Random numbers come from a caller-owned std::mt19937_64 and are turned into doubles here (not by
// std::uniform_real_distribution, whose output differs between standard libraries), so a seed
// gives the same actions everywhere.
#pragma once

#include <array>
#include <cstdint>
#include <random>

#include "wallfollow_rl/actions.hpp"

namespace wallfollow_rl
{

using Rng = std::mt19937_64;
using ActionValues = std::array<double, kNumActions>;

struct ExplorationConfig
{
  double epsilon_start = 0.9;  // at the first episode
  double epsilon_end = 0.1;    // at the last episode
  double temperature = 10.0;   // T of the softmax
};

// Uniform double in [0, 1) from the top 53 bits of one draw.
double uniform01(Rng& rng);

// epsilon for 1-based `episode` of `total`: linear from epsilon_start (episode 1) to epsilon_end
// (episode total); a single-episode run uses epsilon_start. Episodes past `total` keep epsilon_end.
double epsilonAt(const ExplorationConfig& config, int episode, int total);

// Softmax of q / temperature; subtracts the maximum first so that huge values cannot overflow.
ActionValues softmax(const ActionValues& q, double temperature);

// Lowest-index maximum: deterministic, used for greedy driving (run / evaluate).
int greedyAction(const ActionValues& q);

// True when `a` attains the maximum of q.
bool isGreedy(const ActionValues& q, int a);

// Behaviour-policy probabilities: epsilon * softmax + (1 - epsilon) spread evenly over the maxima
// (ties are broken uniformly at random when acting, see chooseAction).
ActionValues behaviourPolicy(const ActionValues& q, double epsilon, double temperature);

struct Choice
{
  int action = 0;
  bool greedy = false;    // `action` attains max Q(s, .)
  bool explored = false;  // the random (softmax) branch was taken
};

// One epsilon-greedy draw: u < epsilon takes the softmax branch, otherwise the greedy action, ties
// broken uniformly. Consumes exactly two draws from rng, whatever the branch, so that the stream
// stays aligned between runs that branch differently.
Choice chooseAction(const ActionValues& q, double epsilon, double temperature, Rng& rng);

// Index drawn from a probability vector with a uniform u in [0, 1).
int sampleIndex(const ActionValues& probabilities, double u);

}  // namespace wallfollow_rl
