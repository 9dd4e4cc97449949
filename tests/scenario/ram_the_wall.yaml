# The go-to-goal controller without its obstacle check: it drives into whatever is ahead.
go_to_goal:
  ros__parameters:
    stop_distance: 0.0
