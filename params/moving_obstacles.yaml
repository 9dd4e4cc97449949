# Moving obstacles, with the paper robot: put after params/robot_paper.yaml.
#   veer scenario suite tests/scenario/moving --out runs/moving \
#     --params params/robot_paper.yaml params/moving_obstacles.yaml
# The tracker's movers predicted with the continuations, turning back at the walls, the
# evasion judged first by where they will be (docs/dwa.md; docs/results.md, sessions 11 and
# 12): over eight noise seeds, 93.8 % of the 24 worlds of tests/scenario/moving_solid (movers
# that keep apart, lanes clear of the posts), with 3.1 % collisions; over four, 88.5 % (9.4 %) of
# tests/scenario/moving_clear, whose movers pass through one another; 70.8 % (22.9 %) of
# tests/scenario/moving (movers through posts); plain DWA 29 %, 23 % and 21 %. Not the paper
# robot's defaults: with it paper cases 2 and 3 collide (moving_growth widens the oncoming
# box until no arc keeps clear of it).
dwa_controller:
  ros__parameters:
    predict_moving_obstacles: true
    # Movers predicted 5 s ahead (4 s by default): 92 % against 82 % on moving_clear (seeds
    # 0 to 3), 78 % against 75 % on moving; 3 s gave 68 % on moving.
    prediction_time: 5.0
    # An arc is admissible only if holding, braking or speeding up along it keeps clear of
    # every mover for prediction_time.
    moving_continuations: true
    # Each tracked mover's disc grows 0.15 m per second ahead: the error of a tracked
    # velocity (p90 0.2 m/s, docs/results.md).
    moving_growth: 0.15
    # Backing away at up to 0.2 m/s (the paper robot's reverse limit, params/robot_paper.yaml's
    # simulator): the way out of a mover's line when nothing ahead keeps clear. Without it
    # the same settings succeed in 68 %.
    min_v: -0.2
    # No mover predicted through a wall or a post: it turns back 0.3 m short of it (where
    # the generated worlds' lanes end). In session 10, 92 % against 84 % on moving_solid, 85 %
    # against 92 % on moving_clear (all of the loss in worlds whose movers pass through one
    # another).
    moving_turn_back: true
    moving_turn_back_clearance: 0.3
    # Every footprint disc 3 cm larger: the distance field measures between cell centres, and
    # a robot turning on the spot beside a post touched it with 2 to 4 cm to spare by it (2 of
    # 192 runs on moving_solid; both succeed with the padding).
    disc_padding: 0.03
