# What one node published on the topics it offers for recording, latched on `record_counts`;
# bag_recorder checks its bag against it (docs/rosbag.md, "Lossless recording").
string node        # the publishing node's name
string[] topics    # resolved topic names
uint64[] counts    # messages published on topics[i] since the recorder listened
uint64 steps       # the node's own step count (simulator: periods advanced; learner: steps taken)
bool final         # the node publishes nothing more: the bag must hold counts[i] of topics[i]
