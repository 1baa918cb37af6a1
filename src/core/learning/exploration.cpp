#include "wallfollow_rl/exploration.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wallfollow_rl
{

double uniform01(Rng& rng)
{
  constexpr double kTwoPowMinus53 = 1.0 / 9007199254740992.0;
  return static_cast<double>(rng() >> 11) * kTwoPowMinus53;
}

double epsilonAt(const ExplorationConfig& config, int episode, int total)
{
  if (total <= 1 || episode <= 1)
  {
    return config.epsilon_start;
  }
  const double progress = std::min(1.0, static_cast<double>(episode - 1) / static_cast<double>(total - 1));
  return config.epsilon_start + (config.epsilon_end - config.epsilon_start) * progress;
}

ActionValues softmax(const ActionValues& q, double temperature)
{
  if (!(temperature > 0.0))
  {
    throw std::invalid_argument("softmax temperature must be positive");
  }
  const double q_max = *std::max_element(q.begin(), q.end());
  ActionValues p{};
  double sum = 0.0;
  for (std::size_t i = 0; i < q.size(); ++i)
  {
    p[i] = std::exp((q[i] - q_max) / temperature);
    sum += p[i];
  }
  // The maximum contributes exp(0) = 1, so sum >= 1 and the division is safe.
  for (double& v : p)
  {
    v /= sum;
  }
  return p;
}

int greedyAction(const ActionValues& q)
{
  return static_cast<int>(std::max_element(q.begin(), q.end()) - q.begin());
}

bool isGreedy(const ActionValues& q, int a)
{
  return q[static_cast<std::size_t>(a)] >= *std::max_element(q.begin(), q.end());
}

ActionValues behaviourPolicy(const ActionValues& q, double epsilon, double temperature)
{
  ActionValues p = softmax(q, temperature);
  const double q_max = *std::max_element(q.begin(), q.end());
  const auto ties = static_cast<double>(std::count(q.begin(), q.end(), q_max));
  for (std::size_t i = 0; i < q.size(); ++i)
  {
    p[i] = epsilon * p[i] + (q[i] == q_max ? (1.0 - epsilon) / ties : 0.0);
  }
  return p;
}

int sampleIndex(const ActionValues& probabilities, double u)
{
  double cumulative = 0.0;
  for (std::size_t i = 0; i < probabilities.size(); ++i)
  {
    cumulative += probabilities[i];
    if (u < cumulative)
    {
      return static_cast<int>(i);
    }
  }
  // Rounding can leave the cumulative sum a hair below 1: the last action with mass takes it.
  for (std::size_t i = probabilities.size(); i-- > 0;)
  {
    if (probabilities[i] > 0.0)
    {
      return static_cast<int>(i);
    }
  }
  return 0;
}

Choice chooseAction(const ActionValues& q, double epsilon, double temperature, Rng& rng)
{
  const double u_branch = uniform01(rng);
  const double u_pick = uniform01(rng);
  Choice c;
  if (u_branch < epsilon)
  {
    c.explored = true;
    c.action = sampleIndex(softmax(q, temperature), u_pick);
  }
  else
  {
    const double q_max = *std::max_element(q.begin(), q.end());
    ActionValues ties{};
    for (std::size_t i = 0; i < q.size(); ++i)
    {
      ties[i] = q[i] == q_max ? 1.0 : 0.0;
    }
    const double n = std::count(ties.begin(), ties.end(), 1.0);
    for (double& t : ties)
    {
      t /= n;
    }
    c.action = sampleIndex(ties, u_pick);
  }
  c.greedy = isGreedy(q, c.action);
  return c;
}

}  // namespace wallfollow_rl
