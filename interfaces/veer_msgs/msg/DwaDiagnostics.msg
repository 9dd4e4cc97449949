# Diagnostics of one Dynamic Window Approach control cycle.

# Time of the control cycle and the frame of the evaluated trajectories.
std_msgs/Header header

# Number of velocity samples evaluated in the dynamic window.
uint32 candidates

# Number of samples whose trajectories are collision free.
uint32 admissible

# Total score of the chosen sample.
float64 best_score

# Heading term of the chosen sample's score.
float64 best_heading

# Obstacle clearance term of the chosen sample's score.
float64 best_dist

# Velocity term of the chosen sample's score.
float64 best_velocity

# Commanded linear velocity [m/s].
float64 v_cmd

# Commanded angular velocity [rad/s].
float64 w_cmd

# Time spent computing this cycle [ms].
float64 compute_time_ms

# Why the controller commanded a stop, empty when it did not.
string stop_reason

# What the local planner did this cycle (the reason for a stop or an evasion, to be read
# without matching text).
uint8 STATE_DRIVING=0
uint8 STATE_INPUT_STOP=1
uint8 STATE_BLOCKED=2
uint8 STATE_EVADING=3
uint8 STATE_TURNING_AT_GOAL=4
uint8 STATE_AT_GOAL=5
uint8 state

# Moving obstacles the planner checked this cycle, and how many of them it dropped as bad
# input (a non-finite value, an absurd speed or size).
uint32 movers
uint32 movers_rejected

# The safety layer after the planner: 0 it let the command through, 1 it slowed it, 2 it
# stopped the robot; the factor it scaled the command by, and the time to contact it saw.
uint8 SAFETY_NONE=0
uint8 SAFETY_SLOWED=1
uint8 SAFETY_STOPPED=2
uint8 safety_action
float64 safety_scale
float64 safety_time_to_contact_s
