# The outcome of one planning request of the Veer global planner, published on
# planner/status after every plan it publishes and when it gives up on a goal.

# Time of the outcome and the frame of the plan.
std_msgs/Header header

# The goal planned for.
geometry_msgs/PoseStamped goal

# True when a plan was published on plan; false when the planner gave up.
bool succeeded

# Why the planner gave up, empty on success.
string reason

# Length of the published plan [m].
float64 length

# Time spent planning [s].
float64 planning_time
