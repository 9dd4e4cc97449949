# The state of the Veer navigator, published on every state change and at a
# steady rate while a goal is active.

# The navigator has no goal.
uint8 IDLE=0
# The navigator is computing a global plan to the goal.
uint8 PLANNING=1
# The local controller is following the plan.
uint8 CONTROLLING=2
# A recovery behaviour is running after the robot got stuck.
uint8 RECOVERING=3
# The robot reached the goal.
uint8 SUCCEEDED=4
# The navigator gave up on the goal.
uint8 ABORTED=5
# The goal was cancelled or an emergency stop was requested.
uint8 STOPPED=6
# A new goal was refused (reason says why); a goal already running goes on.
uint8 REJECTED=7

# Time of this status and the frame of the goal.
std_msgs/Header header

# One of the state constants above.
uint8 state

# Human readable reason for the current state, empty when there is none.
string reason

# The goal being pursued, or the last goal when the navigator is idle.
geometry_msgs/PoseStamped goal

# Remaining path length to the goal [m].
float64 distance_remaining

# Time since the goal was accepted [s].
float64 time_elapsed

# Recoveries run for this goal so far.
uint16 recoveries
