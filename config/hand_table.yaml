format: wallfollow_rl/q_table
format_version: 1
metadata:
  algorithm: hand_written
  package_version: 0.1.0
  world: ""
  episodes_done: 0
  episodes_total: 0
  seed: 0
  sim_seed: 0
  hyperparameters:
    rule: "front close: hard_left; right close/tilted_close: slight_left; good: straight; tilted_far: slight_right; far: hard_right"
actions: [hard_left, slight_left, straight, slight_right, hard_right]
states:
  - index: 0
    label: right=close front=close diag=close left=close
    q: [1, 0, 0, 0, 0]
  - index: 1
    label: right=close front=close diag=close left=far
    q: [1, 0, 0, 0, 0]
  - index: 2
    label: right=close front=close diag=far left=close
    q: [1, 0, 0, 0, 0]
  - index: 3
    label: right=close front=close diag=far left=far
    q: [1, 0, 0, 0, 0]
  - index: 4
    label: right=close front=medium diag=close left=close
    q: [0, 1, 0, 0, 0]
  - index: 5
    label: right=close front=medium diag=close left=far
    q: [0, 1, 0, 0, 0]
  - index: 6
    label: right=close front=medium diag=far left=close
    q: [0, 1, 0, 0, 0]
  - index: 7
    label: right=close front=medium diag=far left=far
    q: [0, 1, 0, 0, 0]
  - index: 8
    label: right=close front=far diag=close left=close
    q: [0, 1, 0, 0, 0]
  - index: 9
    label: right=close front=far diag=close left=far
    q: [0, 1, 0, 0, 0]
  - index: 10
    label: right=close front=far diag=far left=close
    q: [0, 1, 0, 0, 0]
  - index: 11
    label: right=close front=far diag=far left=far
    q: [0, 1, 0, 0, 0]
  - index: 12
    label: right=tilted_close front=close diag=close left=close
    q: [1, 0, 0, 0, 0]
  - index: 13
    label: right=tilted_close front=close diag=close left=far
    q: [1, 0, 0, 0, 0]
  - index: 14
    label: right=tilted_close front=close diag=far left=close
    q: [1, 0, 0, 0, 0]
  - index: 15
    label: right=tilted_close front=close diag=far left=far
    q: [1, 0, 0, 0, 0]
  - index: 16
    label: right=tilted_close front=medium diag=close left=close
    q: [0, 1, 0, 0, 0]
  - index: 17
    label: right=tilted_close front=medium diag=close left=far
    q: [0, 1, 0, 0, 0]
  - index: 18
    label: right=tilted_close front=medium diag=far left=close
    q: [0, 1, 0, 0, 0]
  - index: 19
    label: right=tilted_close front=medium diag=far left=far
    q: [0, 1, 0, 0, 0]
  - index: 20
    label: right=tilted_close front=far diag=close left=close
    q: [0, 1, 0, 0, 0]
  - index: 21
    label: right=tilted_close front=far diag=close left=far
    q: [0, 1, 0, 0, 0]
  - index: 22
    label: right=tilted_close front=far diag=far left=close
    q: [0, 1, 0, 0, 0]
  - index: 23
    label: right=tilted_close front=far diag=far left=far
    q: [0, 1, 0, 0, 0]
  - index: 24
    label: right=good front=close diag=close left=close
    q: [1, 0, 0, 0, 0]
  - index: 25
    label: right=good front=close diag=close left=far
    q: [1, 0, 0, 0, 0]
  - index: 26
    label: right=good front=close diag=far left=close
    q: [1, 0, 0, 0, 0]
  - index: 27
    label: right=good front=close diag=far left=far
    q: [1, 0, 0, 0, 0]
  - index: 28
    label: right=good front=medium diag=close left=close
    q: [0, 0, 1, 0, 0]
  - index: 29
    label: right=good front=medium diag=close left=far
    q: [0, 0, 1, 0, 0]
  - index: 30
    label: right=good front=medium diag=far left=close
    q: [0, 0, 1, 0, 0]
  - index: 31
    label: right=good front=medium diag=far left=far
    q: [0, 0, 1, 0, 0]
  - index: 32
    label: right=good front=far diag=close left=close
    q: [0, 0, 1, 0, 0]
  - index: 33
    label: right=good front=far diag=close left=far
    q: [0, 0, 1, 0, 0]
  - index: 34
    label: right=good front=far diag=far left=close
    q: [0, 0, 1, 0, 0]
  - index: 35
    label: right=good front=far diag=far left=far
    q: [0, 0, 1, 0, 0]
  - index: 36
    label: right=tilted_far front=close diag=close left=close
    q: [1, 0, 0, 0, 0]
  - index: 37
    label: right=tilted_far front=close diag=close left=far
    q: [1, 0, 0, 0, 0]
  - index: 38
    label: right=tilted_far front=close diag=far left=close
    q: [1, 0, 0, 0, 0]
  - index: 39
    label: right=tilted_far front=close diag=far left=far
    q: [1, 0, 0, 0, 0]
  - index: 40
    label: right=tilted_far front=medium diag=close left=close
    q: [0, 0, 0, 1, 0]
  - index: 41
    label: right=tilted_far front=medium diag=close left=far
    q: [0, 0, 0, 1, 0]
  - index: 42
    label: right=tilted_far front=medium diag=far left=close
    q: [0, 0, 0, 1, 0]
  - index: 43
    label: right=tilted_far front=medium diag=far left=far
    q: [0, 0, 0, 1, 0]
  - index: 44
    label: right=tilted_far front=far diag=close left=close
    q: [0, 0, 0, 1, 0]
  - index: 45
    label: right=tilted_far front=far diag=close left=far
    q: [0, 0, 0, 1, 0]
  - index: 46
    label: right=tilted_far front=far diag=far left=close
    q: [0, 0, 0, 1, 0]
  - index: 47
    label: right=tilted_far front=far diag=far left=far
    q: [0, 0, 0, 1, 0]
  - index: 48
    label: right=far front=close diag=close left=close
    q: [1, 0, 0, 0, 0]
  - index: 49
    label: right=far front=close diag=close left=far
    q: [1, 0, 0, 0, 0]
  - index: 50
    label: right=far front=close diag=far left=close
    q: [1, 0, 0, 0, 0]
  - index: 51
    label: right=far front=close diag=far left=far
    q: [1, 0, 0, 0, 0]
  - index: 52
    label: right=far front=medium diag=close left=close
    q: [0, 0, 0, 0, 1]
  - index: 53
    label: right=far front=medium diag=close left=far
    q: [0, 0, 0, 0, 1]
  - index: 54
    label: right=far front=medium diag=far left=close
    q: [0, 0, 0, 0, 1]
  - index: 55
    label: right=far front=medium diag=far left=far
    q: [0, 0, 0, 0, 1]
  - index: 56
    label: right=far front=far diag=close left=close
    q: [0, 0, 0, 0, 1]
  - index: 57
    label: right=far front=far diag=close left=far
    q: [0, 0, 0, 0, 1]
  - index: 58
    label: right=far front=far diag=far left=close
    q: [0, 0, 0, 0, 1]
  - index: 59
    label: right=far front=far diag=far left=far
    q: [0, 0, 0, 0, 1]
