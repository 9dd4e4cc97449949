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
