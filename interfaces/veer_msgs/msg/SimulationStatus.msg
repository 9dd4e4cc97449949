# The state of a simulated run (veer_sim::Simulator), published on /sim/status
# whenever it changes and once a second, latched (transient local).

# The run goes on.
uint8 RUNNING=0
# The robot's centre came within the goal's tolerance.
uint8 SUCCEEDED=1
# The robot's footprint touched an obstacle or a wall.
uint8 COLLIDED=2
# The world's time limit passed first.
uint8 TIMED_OUT=3
# The navigation stack gave up and said so.
uint8 ABORTED=4

# Sim time of this status, in the map frame.
std_msgs/Header header

# The world's name.
string world

# One of the outcome constants above.
uint8 outcome

# Why the run ended, in words; empty while it runs.
string reason

# Distance from the robot's centre to the goal [m].
float64 distance_to_goal

# Distance from the footprint to the nearest obstacle now, and its minimum so far [m].
float64 clearance
float64 min_clearance

# Ground-truth path length so far [m].
float64 path_length
