# Watched states (paper, sec. IV-V; docs/design.md): three states per action whose correct action
# is taken as known. A diagnostic, not a target: docs/results.md measures what each choice costs.
# Each episode the learner reports, per action, the share of visits to these states in which the
# table's greedy choice was the action named here (episodes.csv watched_*, EpisodeStats).
# Labels: right ∈ {close, tilted_close, good, tilted_far, far}, front ∈ {close, medium, far},
# diag, left ∈ {close, far}; see include/wallfollow_rl/state_space.hpp.

hard_left:
  # A wall ahead within 0.5 m with the right wall at the desired distance: an inside corner;
  # going on or turning gently hits the front wall, only the sharp left turn clears it.
  - "right=good front=close diag=close left=far"
  # Wall ahead and the right wall already too close: turning right or going on crashes.
  - "right=tilted_close front=close diag=close left=far"
  # Wall ahead, no wall on the right (the robot meets a wall head-on): turn left so that the wall
  # ends up on the right, the side this robot follows.
  - "right=far front=close diag=close left=far"

slight_left:
  # Right wall under 0.35 m, free ahead: ease away from it; a hard turn would swing the tail in.
  - "right=close front=far diag=close left=far"
  # Right wall at 0.35-0.45 m, free ahead: drift back out towards 0.5 m.
  - "right=tilted_close front=far diag=close left=far"
  # Same in a corridor (a wall on the left too): the left wall is 0.75 m away, room to ease out.
  - "right=tilted_close front=far diag=close left=close"

straight:
  # The reference situation: right wall in the 0.45-0.55 m band, free ahead.
  - "right=good front=far diag=close left=far"
  # In the band in a corridor: nothing to correct.
  - "right=good front=far diag=close left=close"
  # In the band with a wall 0.5-0.75 m ahead: keep going, the turn belongs to "front close".
  - "right=good front=medium diag=close left=far"

slight_right:
  # Right wall at 0.55-0.75 m, free ahead: close in gently towards 0.5 m.
  - "right=tilted_far front=far diag=far left=far"
  # Same in a corridor: the left wall does not change which way to correct.
  - "right=tilted_far front=far diag=far left=close"
  # Drifted out with a wall 0.5-0.75 m ahead: keep closing in; the turn belongs to "front close"
  # (as for the straight state with front=medium above).
  - "right=tilted_far front=medium diag=far left=far"
  # Not "diag=close" with right=tilted_far: the diagonal sector [-90, 0] lies inside the right
  # [245, 335] and front [-30, 30] sectors, so a diagonal reading under 0.5 m makes the right
  # distance < 0.5 m or the front close. Such a state never occurs and would say nothing.

hard_right:
  # Nothing within 0.75 m on the right or ahead: the wall ended (outside corner or the free end of
  # a thin wall, the I-turn); turn hard right to go round it.
  - "right=far front=far diag=far left=far"
  # The same with a wall on the left: still the right wall that is lost.
  - "right=far front=far diag=far left=close"
  # Lost the right wall with a wall 0.5-0.75 m ahead: turning right goes round the corner before
  # the front wall comes close.
  - "right=far front=medium diag=far left=far"
