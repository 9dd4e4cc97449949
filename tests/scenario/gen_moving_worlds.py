#!/usr/bin/env python3
"""Writes the moving-obstacle worlds of the DWA prediction study (issue 6).

Each world is the paper's 10 m x 6 m room: the robot starts at (1, 3) facing the goal at
(9, 3); one to three static obstacles stand off the straight line; two to five obstacles
(discs or boxes) move at 0.1 to 0.5 m/s back and forth across the room, so that they cross
the robot's way, each starting at a time chosen so that it is near the middle when the robot
could be. Same seed and options, same worlds:

    /usr/bin/python3 tests/scenario/gen_moving_worlds.py --seed 42 --count 24 --out tests/scenario/moving

The worlds of tests/scenario/moving/ let a mover's lane run through a static obstacle (the
simulator's movers pass through posts; no real one does, and inside a post it is hidden and
its cells are the post's). With --clear-lanes each mover's path keeps 0.1 m clear of every
static obstacle (the shapes' circumscribed discs), drawn again until it does:

    /usr/bin/python3 tests/scenario/gen_moving_worlds.py --seed 42 --count 24 --clear-lanes \
        --out tests/scenario/moving_clear

The simulator's movers also pass through one another, and in 16 of those 24 worlds two do
at some time within the time limit (their inscribed discs overlap). With --solid-movers a
mover is drawn again until, over the world's time limit, it never comes within 0.05 m of an
earlier one (the circumscribed discs), each moving as the simulator moves it
(src/veer_sim/src/motion.cpp: once, loop or pingpong along its waypoints):

    /usr/bin/python3 tests/scenario/gen_moving_worlds.py --seed 42 --count 24 --clear-lanes \
        --solid-movers --out tests/scenario/moving_solid

Options for harder sets (all off by default; without them the worlds are those above):

  --speed-range LO HI   the crossers', groups' and stoppers' speeds (default 0.1 0.5 m/s).
  --groups              one mover of the world (one or two when it has four or five) is a
                        group of 2 or 3 discs crossing the room side by side in parallel lanes
                        0.5 to 0.8 m apart, at one speed and start time, back and forth like
                        the other crossers; each disc's radius is 0.15 to 0.25 m and leaves
                        0.08 m between neighbours.
  --stoppers            one more mover that goes once along its path and stays at its end, a
                        point in the robot's corridor (3 <= x <= 7, 2.7 <= y <= 3.3) at least
                        1.0 m clear of every static obstacle, which it reaches 0.5 to 4 s
                        before the robot could: the robot has to go round it.
  --people              the single movers walk like people: discs of radius 0.2 to 0.3 m at
                        0.3 to 1.2 m/s (not --speed-range) along 3 to 5 waypoints with turns
                        of 35 to 120 degrees, in loop or pingpong, crossing the robot's line
                        about when the robot could be there; the stopper turns once on its way.
  --name-prefix PREFIX  the worlds' names and files: PREFIX_00.yaml, ... (default moving).

With any of --groups, --stoppers or --people, every mover of the world also keeps clear of
the robot's start and goal: in the first 5 s its circumscribed disc stays 1.0 m from the
start (1, 3) and 0.6 m from the goal (9, 3); within the time limit it never comes within
0.3 m of the goal; a once mover's last waypoint is 1.0 m from both; and its waypoints are
0.15 m inside the room. The new movers are checked with the values as written (two decimals,
start times one), and --solid-movers samples the motion so often that two movers come at
most 0.1 m closer from one sample to the next. A world where some mover finds no room in
1000 draws is drawn again from the start (up to 100 times), so that with --solid-movers
crowded worlds come out less often than the draw of their number of movers says.

The development sets and the held-out sets (other seeds) of the moving-obstacle study are
written outside the repository:

    G=tests/scenario/gen_moving_worlds.py
    /usr/bin/python3 $G --seed 101 --count 24 --clear-lanes --solid-movers \
        --name-prefix dev_solid --out runs/worlds/dev_solid
    /usr/bin/python3 $G --seed 102 --count 24 --name-prefix dev_through --out runs/worlds/dev_through
    /usr/bin/python3 $G --seed 103 --count 24 --clear-lanes --solid-movers --speed-range 0.3 0.8 \
        --groups --stoppers --people --name-prefix dev_hard --out runs/worlds/dev_hard
    /usr/bin/python3 $G --seed 201 --count 24 --clear-lanes --solid-movers \
        --name-prefix test_solid --out runs/worlds/test_solid
    /usr/bin/python3 $G --seed 202 --count 24 --name-prefix test_through --out runs/worlds/test_through
    /usr/bin/python3 $G --seed 203 --count 24 --clear-lanes --solid-movers --speed-range 0.3 0.8 \
        --groups --stoppers --people --name-prefix test_hard --out runs/worlds/test_hard
"""
import argparse
import math
import os
import random


def segment_distance(p, a, b):
    """The distance from point p to the segment a-b."""
    dx, dy = b[0] - a[0], b[1] - a[1]
    length2 = dx * dx + dy * dy
    u = 0.0 if length2 == 0.0 else max(0.0, min(1.0, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / length2))
    return math.hypot(p[0] - a[0] - u * dx, p[1] - a[1] - u * dy)


TIME_LIMIT_S = 60.0
START = (1.0, 3.0)
GOAL = (9.0, 3.0)
ROOM = (0.0, 0.0, 10.0, 6.0)  # xmin, ymin, xmax, ymax


def pingpong_at(lane, t):
    """Where a mover (x0, y0, x1, y1, speed, start) is at time t, as the simulator moves it."""
    x0, y0, x1, y1, speed, start = lane
    length = math.hypot(x1 - x0, y1 - y0)
    s = math.fmod(speed * max(0.0, t - start), 2.0 * length)
    u = (s if s <= length else 2.0 * length - s) / length
    return x0 + (x1 - x0) * u, y0 + (y1 - y0) * u


def _norm(a, b):
    dx, dy = b[0] - a[0], b[1] - a[1]
    return math.sqrt(dx * dx + dy * dy)


def point_along(points, s):
    """The point at arc length s along the polyline through `points` (s is clamped to it)."""
    for a, b in zip(points, points[1:]):
        length = _norm(a, b)
        if s <= length:
            if length > 0.0:
                return a[0] + (b[0] - a[0]) * (s / length), a[1] + (b[1] - a[1]) * (s / length)
            return a
        s -= length
    return points[-1]


def path_length(points):
    return sum(_norm(a, b) for a, b in zip(points, points[1:]))


class Mover:
    """A moving obstacle as written: `points` its waypoints, `reach` its circumscribed radius."""

    def __init__(self, shape, reach, points, mode, speed, start):
        self.shape, self.reach, self.mode = shape, reach, mode
        self.points = [(round(x, 2), round(y, 2)) for x, y in points]
        self.speed, self.start = round(speed, 2), round(start, 1)

    def path(self):
        """The polyline it moves along: a loop goes on from the last waypoint to the first."""
        return self.points + [self.points[0]] if self.mode == "loop" else self.points

    def segments(self):
        p = self.path()
        return list(zip(p, p[1:]))

    def center_at(self, t):
        """Its centre at time t, as veer::sim::dynamic_obstacle_center puts it."""
        if self.mode == "pingpong" and len(self.points) == 2:
            (x0, y0), (x1, y1) = self.points
            return pingpong_at((x0, y0, x1, y1, self.speed, self.start), t)
        path = self.path()
        total = path_length(path)
        travelled = self.speed * max(0.0, t - self.start)
        if total <= 0.0 or travelled <= 0.0:
            return path[0]
        if self.mode == "once":
            return point_along(path, travelled)
        if self.mode == "loop":
            return point_along(path, math.fmod(travelled, total))
        s = math.fmod(travelled, 2.0 * total)
        return point_along(path, s if s <= total else 2.0 * total - s)

    def visited(self, t_end):
        """The polyline of the points it passes through from time 0 to t_end (for each mode,
        the path from its start up to the arc length travelled, or all of it)."""
        path = self.path()
        s_max = min(self.speed * max(0.0, t_end - self.start), path_length(path))
        out = [path[0]]
        for a, b in zip(path, path[1:]):
            length = _norm(a, b)
            if s_max <= length:
                if s_max > 0.0:
                    out.append(point_along([a, b], s_max))
                break
            out.append(b)
            s_max -= length
        return out

    def track(self, dt):
        return [self.center_at(k * dt) for k in range(int(TIME_LIMIT_S / dt) + 1)]

    def line(self):
        points = ", ".join(f"[{x:.2f}, {y:.2f}]" for x, y in self.points)
        return (f"  - {{{self.shape}, speed: {self.speed:.2f}, waypoints: [{points}], "
                f"mode: {self.mode}, start_time_s: {self.start:.1f}}}")


def polyline_distance(p, polyline):
    if len(polyline) == 1:
        return math.hypot(p[0] - polyline[0][0], p[1] - polyline[0][1])
    return min(segment_distance(p, a, b) for a, b in zip(polyline, polyline[1:]))


def keeps_apart(track, reach, others, gap=0.05):
    """Whether a mover at the points of `track` never comes within `gap` of any of `others`
    ((track, reach) pairs sampled at the same times)."""
    for other, other_reach in others:
        for (x, y), (ox, oy) in zip(track, other):
            if math.hypot(x - ox, y - oy) < reach + other_reach + gap:
                return False
    return True


def keeps_clear_of_ends(mover):
    """Whether `mover` keeps clear of the robot's start and goal (see the module's doc)."""
    r = mover.reach
    xmin, ymin, xmax, ymax = ROOM
    margin = r + 0.15
    if not all(xmin + margin <= x <= xmax - margin and ymin + margin <= y <= ymax - margin
               for x, y in mover.points):
        return False
    early = mover.visited(5.0)
    if polyline_distance(START, early) < r + 1.0 or polyline_distance(GOAL, early) < r + 0.6:
        return False
    if polyline_distance(GOAL, mover.visited(TIME_LIMIT_S)) < r + 0.3:
        return False
    if mover.mode == "once":
        end = mover.points[-1]
        if min(math.hypot(end[0] - START[0], end[1] - START[1]),
               math.hypot(end[0] - GOAL[0], end[1] - GOAL[1])) < r + 1.0:
            return False
    return True


def clear_of_statics(mover, static_discs):
    return all(segment_distance((sx, sy), a, b) > mover.reach + sr + 0.1
               for a, b in mover.segments() for sx, sy, sr in static_discs)


def crossing_of_line(points):
    """(arc length, x) where the polyline first crosses y = 3 with 2.5 <= x <= 8, or None."""
    s = 0.0
    for a, b in zip(points, points[1:]):
        if (a[1] - 3.0) * (b[1] - 3.0) <= 0.0 and a[1] != b[1]:
            u = (3.0 - a[1]) / (b[1] - a[1])
            x = a[0] + (b[0] - a[0]) * u
            if 2.5 <= x <= 8.0:
                return s + u * _norm(a, b), x
        s += _norm(a, b)
    return None


def turn_angle(a, b, c):
    h0 = math.atan2(b[1] - a[1], b[0] - a[0])
    h1 = math.atan2(c[1] - b[1], c[0] - b[0])
    return abs(math.remainder(h1 - h0, 2.0 * math.pi))


def draw_crosser(rng, speed_range, static_discs, clear_lanes):
    """A disc or box going back and forth across the room, or None when its lane is not clear
    of the static obstacles (with `clear_lanes`)."""
    x = rng.uniform(2.8, 8.0)
    speed = rng.uniform(*speed_range)
    y0, y1 = (0.6, 5.4) if rng.random() < 0.5 else (5.4, 0.6)
    # Near the robot's line (y = 3) about when the robot, at up to 0.6 m/s, reaches x.
    arrive = (x - 1.0) / rng.uniform(0.35, 0.6)
    start = max(0.0, arrive - abs(3.0 - y0) / speed + rng.uniform(-2.0, 2.0))
    dx = rng.uniform(-1.0, 1.0)
    if rng.random() < 0.5:
        radius = rng.uniform(0.15, 0.3)
        shape, reach = "type: circle, radius: %.2f" % radius, radius
    else:
        w, h = rng.uniform(0.3, 0.5), rng.uniform(0.3, 0.5)
        shape, reach = "type: rectangle, width: %.2f, height: %.2f" % (w, h), 0.5 * math.hypot(w, h)
    if clear_lanes and not all(
            segment_distance((sx, sy), (x, y0), (x + dx, y1)) > reach + sr + 0.1
            for sx, sy, sr in static_discs):
        return None
    return [Mover(shape, reach, [(x, y0), (x + dx, y1)], "pingpong", speed, start)]


def draw_group(rng, speed_range):
    """Two or three discs crossing the room side by side, in parallel lanes."""
    k, spacing = rng.randint(2, 3), rng.uniform(0.5, 0.8)
    x = rng.uniform(2.8, 8.0)
    speed = rng.uniform(*speed_range)
    y0, y1 = (0.8, 5.2) if rng.random() < 0.5 else (5.2, 0.8)
    arrive = (x - 1.0) / rng.uniform(0.35, 0.6)
    start = max(0.0, arrive - abs(3.0 - y0) / speed + rng.uniform(-2.0, 2.0))
    dx = rng.uniform(-1.0, 1.0)
    length = math.hypot(dx, y1 - y0)
    nx, ny = -(y1 - y0) / length, dx / length
    r_max = min(0.25, 0.5 * (spacing - 0.08))
    group = []
    for j in range(k):
        offset = (j - 0.5 * (k - 1)) * spacing
        radius = rng.uniform(0.15, r_max)
        group.append(Mover("type: circle, radius: %.2f" % radius, round(radius, 2),
                           [(x + offset * nx, y0 + offset * ny),
                            (x + dx + offset * nx, y1 + offset * ny)],
                           "pingpong", speed, start))
    return group


def draw_person(rng):
    """A disc walking 3 to 5 waypoints with turns, in loop or pingpong, that crosses y = 3;
    None when the drawn path does not."""
    n, mode = rng.randint(3, 5), rng.choice(["loop", "pingpong"])
    radius, speed = rng.uniform(0.2, 0.3), rng.uniform(0.3, 1.2)
    below = rng.random() < 0.5
    points = [(rng.uniform(2.0, 8.5), rng.uniform(0.7, 2.0) if below else rng.uniform(4.0, 5.3))]
    heading = math.radians(rng.uniform(30.0, 150.0)) * (1.0 if below else -1.0)
    for i in range(1, n):
        if i > 1:
            heading += math.radians(rng.uniform(35.0, 120.0)) * rng.choice([-1.0, 1.0])
        step = rng.uniform(1.2, 3.0)
        points.append((points[-1][0] + step * math.cos(heading),
                       points[-1][1] + step * math.sin(heading)))
    robot_speed, late = rng.uniform(0.35, 0.6), rng.uniform(-2.0, 2.0)
    person = Mover("type: circle, radius: %.2f" % radius, round(radius, 2), points, mode, speed, 0.0)
    if mode == "loop" and (_norm(person.points[-1], person.points[0]) < 0.8 or
                           turn_angle(person.points[-2], person.points[-1], person.points[0]) < 0.3):
        return None
    crossing = crossing_of_line(person.points)
    if crossing is None:
        return None
    s, x = crossing
    # Near the robot's line about when the robot reaches x.
    person.start = round(max(0.0, (x - 1.0) / robot_speed - s / person.speed + late), 1)
    return [person]


def draw_stopper(rng, speed_range, people, static_discs):
    """A mover that goes once along its path to a point in the robot's corridor and stays
    there; None when that point is within 1.0 m of a static obstacle."""
    ex, ey = rng.uniform(3.0, 7.0), rng.uniform(2.7, 3.3)
    y0 = 0.7 if rng.random() < 0.5 else 5.3
    x0 = ex + rng.uniform(-1.5, 1.5)
    points = [(x0, y0)]
    if people:
        points.append((x0 + rng.uniform(-1.5, 1.5), y0 + (ey - y0) * rng.uniform(0.3, 0.7)))
    points.append((ex, ey))
    speed = rng.uniform(*speed_range)
    if people or rng.random() < 0.5:
        radius = round(rng.uniform(0.2, 0.3) if people else rng.uniform(0.15, 0.3), 2)
        shape, reach = "type: circle, radius: %.2f" % radius, radius
    else:
        w, h = round(rng.uniform(0.3, 0.5), 2), round(rng.uniform(0.3, 0.5), 2)
        shape, reach = "type: rectangle, width: %.2f, height: %.2f" % (w, h), 0.5 * math.hypot(w, h)
    robot_speed, lead = rng.uniform(0.35, 0.6), rng.uniform(0.5, 4.0)
    stopper = Mover(shape, reach, points, "once", speed, 0.0)
    if people and turn_angle(*stopper.points) < 0.3:
        return None
    end = stopper.points[-1]
    if any(math.hypot(end[0] - sx, end[1] - sy) - sr - reach < 1.0 for sx, sy, sr in static_discs):
        return None
    # At its stop `lead` seconds before the robot could reach it.
    arrive = (end[0] - START[0]) / robot_speed - lead
    stopper.start = round(max(0.0, arrive - path_length(stopper.points) / stopper.speed), 1)
    return [stopper]


class NoRoom(Exception):
    """No draw of a mover in 1000 kept to the rules."""


def world_text(index, rng, *args, **kwargs):
    """The text of world `index`, drawn from `rng` (see draw_world for the options); a world
    where some mover finds no room is drawn again from the start, up to 100 times."""
    for _ in range(100):
        try:
            return draw_world(index, rng, *args, **kwargs)
        except NoRoom as e:
            why = e
    raise SystemExit(f"world {index}: {why} in 1000 draws, in each of 100 worlds")


def draw_world(index, rng, clear_lanes=False, solid_movers=False, speed_range=(0.1, 0.5),
               groups=False, stoppers=False, people=False, name_prefix="moving"):
    lines = [
        f"# Generated by tests/scenario/gen_moving_worlds.py (seed and index in the name).",
        f"name: {name_prefix}_{index:02d}",
        "frame: map",
        "bounds: {xmin: 0.0, ymin: 0.0, xmax: 10.0, ymax: 6.0}",
        "walls: true",
        "robot:",
        "  start: {x: 1.0, y: 3.0, yaw: 0.0}",
        "goal: {x: 9.0, y: 3.0, xy_tolerance: 0.25}",
        f"limits: {{time_s: {TIME_LIMIT_S:.0f}}}",
    ]
    statics = []
    static_discs = []  # (x, y, circumscribed radius) as drawn, for the crossers
    written_discs = []  # the same as written, for the other movers
    for _ in range(rng.randint(1, 3)):
        while True:
            x, y = rng.uniform(3.0, 7.5), rng.choice([rng.uniform(0.9, 2.2), rng.uniform(3.8, 5.1)])
            if all(math.hypot(x - sx, y - sy) > 1.2 for sx, sy in statics):
                break
        statics.append((x, y))
    lines.append("obstacles:")
    for x, y in statics:
        if rng.random() < 0.5:
            r = rng.uniform(0.15, 0.35)
            lines.append(f"  - {{type: circle, x: {x:.2f}, y: {y:.2f}, radius: {r:.2f}}}")
            written_discs.append((round(x, 2), round(y, 2), round(r, 2)))
        else:
            w, h = rng.uniform(0.3, 0.6), rng.uniform(0.3, 0.6)
            r = 0.5 * math.hypot(w, h)
            lines.append(f"  - {{type: rectangle, x: {x:.2f}, y: {y:.2f}, width: {w:.2f}, "
                         f"height: {h:.2f}, yaw: {rng.uniform(-0.8, 0.8):.2f}}}")
            written_discs.append((round(x, 2), round(y, 2), 0.5 * math.hypot(round(w, 2), round(h, 2))))
        static_discs.append((x, y, r))
    lines.append("dynamic_obstacles:")
    hard = groups or stoppers or people
    # Sampled so often that two movers come at most 0.1 m closer from one sample to the next.
    dt = 0.1 * min(1.0, 0.5 / max(speed_range[1], 1.2 if people else 0.0))
    units = rng.randint(2, 5)
    n_groups = (1 if units <= 3 else rng.randint(1, 2)) if groups else 0
    kinds = (["stopper"] if stoppers else []) + ["group"] * n_groups + ["single"] * (units - n_groups)
    movers = []  # (track, reach) of those drawn so far
    for kind in kinds:
        for _ in range(1000):
            if kind == "stopper":
                unit = draw_stopper(rng, speed_range, people, written_discs)
            elif kind == "group":
                unit = draw_group(rng, speed_range)
            elif people:
                unit = draw_person(rng)
            else:
                unit = draw_crosser(rng, speed_range, static_discs, clear_lanes)
            if unit is None:
                continue
            if hard and not all(keeps_clear_of_ends(m) for m in unit):
                continue
            # (A crosser's lane is checked as it is drawn.)
            if clear_lanes and (kind != "single" or people) and not all(
                    clear_of_statics(m, written_discs) for m in unit):
                continue
            tracks = [(m.track(dt), m.reach) for m in unit] if solid_movers else []
            if solid_movers and not all(
                    keeps_apart(track, reach, movers + tracks[:j]) for j, (track, reach) in enumerate(tracks)):
                continue
            break
        else:
            raise NoRoom(f"no {kind} mover clear of the static obstacles"
                         f"{' and the other movers' if solid_movers else ''}")
        movers += tracks
        lines += [m.line() for m in unit]
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seed", type=int, default=42)
    ap.add_argument("--count", type=int, default=24)
    ap.add_argument("--clear-lanes", action="store_true",
                    help="keep each mover's path 0.1 m clear of every static obstacle")
    ap.add_argument("--solid-movers", action="store_true",
                    help="keep each mover 0.05 m clear of the others at every time of the limit")
    ap.add_argument("--speed-range", type=float, nargs=2, metavar=("LO", "HI"), default=[0.1, 0.5],
                    help="the speeds of the crossers, groups and stoppers, m/s (default 0.1 0.5)")
    ap.add_argument("--groups", action="store_true",
                    help="one or two movers a world are groups of 2-3 crossing side by side")
    ap.add_argument("--stoppers", action="store_true",
                    help="one more mover a world goes once to a point in the robot's way and stays")
    ap.add_argument("--people", action="store_true",
                    help="single movers walk 3-5 waypoints with turns at 0.3-1.2 m/s (loop or pingpong)")
    ap.add_argument("--name-prefix", default="moving", metavar="PREFIX",
                    help="the worlds' names and files: PREFIX_00.yaml, ... (default moving)")
    ap.add_argument("--out", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "moving"))
    a = ap.parse_args()
    if a.count < 1:
        ap.error("--count must be at least 1")
    if not 0.01 <= a.speed_range[0] <= a.speed_range[1]:
        ap.error("--speed-range needs 0.01 <= LO <= HI")
    rng = random.Random(a.seed)
    os.makedirs(a.out, exist_ok=True)
    for i in range(a.count):
        with open(os.path.join(a.out, f"{a.name_prefix}_{i:02d}.yaml"), "w") as f:
            f.write(world_text(i, rng, a.clear_lanes, a.solid_movers, tuple(a.speed_range),
                               a.groups, a.stoppers, a.people, a.name_prefix))
    print(f"wrote {a.count} worlds to {a.out}")


if __name__ == "__main__":
    main()
