# A contact between the robot body and a wall, published by the simulator when a contact begins.
# header.stamp: simulated time of the contact; header.frame_id: the world frame ("map").
Header header
geometry_msgs/Pose2D pose      # robot base_footprint pose at the contact (x, y in m, theta in rad), world frame
geometry_msgs/Point contact    # contact point in the world frame (m)
string wall                    # name of the wall that was touched
