// What the page knows of the robot's world, built from decoded ROS messages: the frames (tf,
// in 2D), the map and the local costmap, the scan in the map frame, the robot's pose, footprint
// and trail, the plan, the markers, the goal, the navigator's state and the plots' series.
// No drawing and no sockets here.

export const NAV_STATES = ["idle", "planning", "controlling", "recovering", "succeeded",
  "aborted", "stopped", "rejected"];

export function yawOf(q) {
  return Math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z));
}

export function compose(a, b) {
  const c = Math.cos(a.yaw);
  const s = Math.sin(a.yaw);
  return { x: a.x + c * b.x - s * b.y, y: a.y + s * b.x + c * b.y, yaw: a.yaw + b.yaw };
}

const stampSeconds = (stamp) => stamp.sec + stamp.nanosec * 1e-9;

export class Scene {
  constructor() {
    this.fixedFrame = "map";
    this.parents = new Map(); // child frame -> {parent, x, y, yaw}
    this.map = null;
    this.costmap = null;
    this.scanPoints = [];
    this.robot = null; // pose of base_link in the fixed frame
    this.footprint = [[0.25, 0.2], [-0.25, 0.2], [-0.25, -0.2], [0.25, -0.2]];
    this.trail = [];
    this.plan = [];
    this.markers = new Map(); // topic -> Map(ns/id -> marker)
    this.goal = null;
    this.navigation = null;
    this.velocity = []; // [t, v]
    this.heading = []; // [t, degrees]
    this.lastScan = null;
  }

  // The pose of `frame` in the fixed frame, or null when tf does not join them.
  poseOf(frame) {
    let pose = { x: 0, y: 0, yaw: 0 };
    let f = frame.replace(/^\//, "");
    for (let depth = 0; depth < 16; depth++) {
      if (f === this.fixedFrame) return pose;
      const link = this.parents.get(f);
      if (!link) return null;
      pose = compose(link, pose);
      f = link.parent;
    }
    return null;
  }

  onTf(message) {
    for (const t of message.transforms) {
      const r = t.transform.rotation;
      this.parents.set(t.child_frame_id.replace(/^\//, ""), {
        parent: t.header.frame_id.replace(/^\//, ""),
        x: t.transform.translation.x,
        y: t.transform.translation.y,
        yaw: yawOf(r),
      });
    }
    this.updateRobot();
  }

  onMap(message) {
    this.map = message;
    if (message.header.frame_id) this.fixedFrame = message.header.frame_id.replace(/^\//, "");
  }

  onCostmap(message) {
    this.costmap = message;
  }

  onScan(message) {
    this.lastScan = message;
    this.projectScan();
  }

  projectScan() {
    const scan = this.lastScan;
    if (!scan) return;
    const laser = this.poseOf(scan.header.frame_id);
    if (!laser) return;
    const points = [];
    for (let i = 0; i < scan.ranges.length; i++) {
      const r = scan.ranges[i];
      if (!(r >= scan.range_min && r <= scan.range_max)) continue;
      const a = laser.yaw + scan.angle_min + i * scan.angle_increment;
      points.push([laser.x + r * Math.cos(a), laser.y + r * Math.sin(a)]);
    }
    this.scanPoints = points;
  }

  onOdometry(message) {
    const t = stampSeconds(message.header.stamp);
    this.velocity.push([t, message.twist.twist.linear.x]);
    this.updateRobot();
    if (this.robot) this.heading.push([t, (this.robot.yaw * 180) / Math.PI]);
    const keep = (series) => {
      while (series.length > 4000) series.shift();
    };
    keep(this.velocity);
    keep(this.heading);
  }

  updateRobot() {
    const pose = this.poseOf("base_link");
    if (!pose) return;
    this.robot = pose;
    const last = this.trail[this.trail.length - 1];
    if (!last || Math.hypot(last[0] - pose.x, last[1] - pose.y) > 0.02) this.trail.push([pose.x, pose.y]);
    this.projectScan();
  }

  onPlan(message) {
    this.plan = message.poses.map((p) => [p.pose.position.x, p.pose.position.y]);
  }

  onMarkers(topic, message) {
    let markers = this.markers.get(topic);
    if (!markers) {
      markers = new Map();
      this.markers.set(topic, markers);
    }
    for (const m of message.markers) {
      const key = `${m.ns}/${m.id}`;
      if (m.action === 3) markers.clear();
      else if (m.action === 2) markers.delete(key);
      else markers.set(key, m);
    }
  }

  onNavigation(message) {
    this.navigation = message;
    const active = message.state >= 1 && message.state <= 3;
    if (active) {
      const p = message.goal.pose;
      this.goal = { x: p.position.x, y: p.position.y, orientation: p.orientation };
    }
  }
}
