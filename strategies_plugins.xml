<library path="lib/libwallfollow_rl_strategies">
  <class name="q_learning" type="wallfollow_rl::QLearning" base_class_type="wallfollow_rl::UpdateStrategy">
    <description>Off-policy TD control, the paper's eq. 13: target r + gamma * max_a' Q(s', a').</description>
  </class>
  <class name="sarsa" type="wallfollow_rl::Sarsa" base_class_type="wallfollow_rl::UpdateStrategy">
    <description>On-policy TD control, the paper's eq. 15: target r + gamma * Q(s', a').</description>
  </class>
  <class name="sarsa_lambda" type="wallfollow_rl::SarsaLambda" base_class_type="wallfollow_rl::UpdateStrategy">
    <description>SARSA with eligibility traces (replacing or accumulating), parameter lambda.</description>
  </class>
  <class name="expected_sarsa" type="wallfollow_rl::ExpectedSarsa" base_class_type="wallfollow_rl::UpdateStrategy">
    <description>Expected SARSA: target r + gamma * E_pi[Q(s', .)] under the behaviour policy.</description>
  </class>
  <class name="double_q" type="wallfollow_rl::DoubleQLearning" base_class_type="wallfollow_rl::UpdateStrategy">
    <description>Double Q-learning: two tables, one selects the action and the other evaluates it.</description>
  </class>
</library>
