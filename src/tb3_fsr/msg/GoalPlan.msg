# A plan for one navigation goal (navigator -> controllers on /navigator/plan): the controller echoes goal_id in
# /controller/status. An empty path stops the robot: the controller decelerates to rest and goes IDLE.
string goal_id
nav_msgs/Path path
