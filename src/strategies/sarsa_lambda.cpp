#include <pluginlib/class_list_macros.hpp>

#include <cmath>
#include <stdexcept>

#include "wallfollow_rl/builtin_strategies.hpp"

namespace wallfollow_rl
{

void SarsaLambda::onInitialize()
{
  lambda_ = param("lambda", 0.9);
  const double replacing = param("replacing_traces", 1.0);
  if (!(lambda_ >= 0.0 && lambda_ <= 1.0))
  {
    throw std::invalid_argument("strategy 'sarsa_lambda': lambda must be in [0, 1]");
  }
  if (replacing != 0.0 && replacing != 1.0)
  {
    throw std::invalid_argument("strategy 'sarsa_lambda': replacing_traces must be 1 (replacing) or 0 (accumulating)");
  }
  replacing_ = replacing == 1.0;
  traces_.fill(0.0);
}

void SarsaLambda::beginEpisode()
{
  traces_.fill(0.0);
}

void SarsaLambda::update(QTable& q, const Experience& t, const NextStep& next, Rng& /*rng*/)
{
  if (!t.terminal && next.action < 0)
  {
    throw std::logic_error("sarsa_lambda: a non-terminal update needs the next action");
  }
  const double bootstrap = t.terminal ? 0.0 : discount(t) * q.at(t.next_state, next.action);
  const double delta = t.reward + bootstrap - q.at(t.state, t.action);
  if (traces_.numStates() != q.numStates())
  {
    traces_ = QTable(q.numStates());
  }
  double& e = traces_.at(t.state, t.action);
  e = replacing_ ? 1.0 : e + 1.0;
  // Over a hold of k steps the trace decays once per step, as k single-step updates would.
  const double decay = std::pow(gamma() * lambda_, t.steps);
  for (int s = 0; s < q.numStates(); ++s)
  {
    for (int a = 0; a < kNumActions; ++a)
    {
      double& trace = traces_.at(s, a);
      if (trace != 0.0)
      {
        q.at(s, a) += alpha() * delta * trace;
        trace *= decay;
      }
    }
  }
  if (t.terminal)
  {
    traces_.fill(0.0);
  }
}

}  // namespace wallfollow_rl

PLUGINLIB_EXPORT_CLASS(wallfollow_rl::SarsaLambda, wallfollow_rl::UpdateStrategy)
