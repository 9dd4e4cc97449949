// The built-in live view: a Foxglove WebSocket client of the page's own server. It subscribes
// to the topics it draws (chosen by type), decodes their CDR from the advertised ros2msg
// schemas, draws the scene on every animation frame, and sends a click (drag: with a heading)
// as a goal on /goal_pose by clientPublish. Its state is window.veerView, for tests.
import { FoxgloveClient } from "@foxglove/ws-protocol";
import { parse } from "@foxglove/rosmsg";
import { MessageReader, MessageWriter } from "@foxglove/rosmsg2-serialization";

import { NAV_STATES, Scene } from "./scene.js";
import { Renderer, plot } from "./draw.js";

const scene = new Scene();
const renderer = new Renderer(document.getElementById("map"));
const state = {
  connected: false,
  channels: 0,
  messages: 0,
  goalsSent: [],
  errors: [],
  drawn: renderer.drawn,
  scene,
  view: renderer.view,
};
window.veerView = state;

// Which topics are drawn, by their type (and name where one type serves several).
function handlerOf(channel) {
  switch (channel.schemaName) {
    case "nav_msgs/msg/OccupancyGrid":
      if (channel.topic === "/map") return (m) => scene.onMap(m);
      if (channel.topic === "/local_costmap/costmap") return (m) => scene.onCostmap(m);
      return null;
    case "sensor_msgs/msg/LaserScan":
      return channel.topic === "/scan" ? (m) => scene.onScan(m) : null;
    case "nav_msgs/msg/Odometry":
      return channel.topic === "/odom" ? (m) => scene.onOdometry(m) : null;
    case "tf2_msgs/msg/TFMessage":
      return (m) => scene.onTf(m);
    case "nav_msgs/msg/Path":
      return channel.topic === "/plan" ? (m) => scene.onPlan(m) : null;
    case "visualization_msgs/msg/MarkerArray":
      return (m) => scene.onMarkers(channel.topic, m);
    case "veer_msgs/msg/NavigationStatus":
      return (m) => scene.onNavigation(m);
    default:
      return null;
  }
}

const url = `ws://${window.location.host || "127.0.0.1:8765"}/`;
const client = new FoxgloveClient({ ws: new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]) });
const channels = new Map(); // channel id -> channel
const subscriptions = new Map(); // subscription id -> {handler, reader}
let goalChannel = null;
let goalWriter = null;

client.on("open", () => {
  state.connected = true;
  document.getElementById("connection").textContent = `connected to ${url}`;
  client.getParameters(["/local_costmap.footprint"], "footprint");
});
client.on("close", () => {
  state.connected = false;
  document.getElementById("connection").textContent = "disconnected";
});
client.on("error", (e) => state.errors.push(String(e && e.message ? e.message : e)));
client.on("status", (s) => {
  if (s.level === 2) state.errors.push(s.message);
});
client.on("parameterValues", ({ id, parameters }) => {
  const footprint = parameters.find((p) => p.name === "/local_costmap.footprint");
  if (id === "footprint" && footprint && Array.isArray(footprint.value) && footprint.value.length >= 6) {
    const corners = [];
    for (let k = 0; k + 1 < footprint.value.length; k += 2) corners.push([footprint.value[k], footprint.value[k + 1]]);
    scene.footprint = corners;
  }
});
client.on("advertise", (list) => {
  for (const channel of list) {
    channels.set(channel.id, channel);
    state.channels = channels.size;
    const handler = handlerOf(channel);
    if (!handler || channel.encoding !== "cdr") continue;
    const reader = new MessageReader(parse(channel.schema, { ros2: true }));
    subscriptions.set(client.subscribe(channel.id), { handler, reader });
  }
});
client.on("unadvertise", (ids) => {
  for (const id of ids) channels.delete(id);
  state.channels = channels.size;
});
client.on("message", ({ subscriptionId, data }) => {
  const s = subscriptions.get(subscriptionId);
  if (!s) return;
  try {
    s.handler(s.reader.readMessage(data));
    state.messages++;
  } catch (e) {
    state.errors.push(`cannot decode a message: ${e.message}`);
  }
});

// A PoseStamped writer from whichever advertised schema defines PoseStamped.
function poseStampedWriter() {
  for (const channel of channels.values()) {
    if (channel.schemaEncoding !== "ros2msg") continue;
    const definitions = parse(channel.schema, { ros2: true });
    const root = channel.schemaName === "geometry_msgs/msg/PoseStamped" ? definitions[0]
      : definitions.find((d) => d.name === "geometry_msgs/PoseStamped" || d.name === "geometry_msgs/msg/PoseStamped");
    if (root) return new MessageWriter([root, ...definitions.filter((d) => d !== root)]);
  }
  return null;
}

function sendGoal(x, y, yaw) {
  if (!goalWriter) goalWriter = poseStampedWriter();
  if (!goalWriter) {
    state.errors.push("no advertised schema defines geometry_msgs/PoseStamped yet");
    return;
  }
  if (goalChannel === null) {
    goalChannel = client.advertise({ topic: "/goal_pose", encoding: "cdr", schemaName: "geometry_msgs/msg/PoseStamped" });
  }
  // All zeros: any heading (the navigator's convention).
  const orientation = yaw === undefined ? { x: 0, y: 0, z: 0, w: 0 }
    : { x: 0, y: 0, z: Math.sin(yaw / 2), w: Math.cos(yaw / 2) };
  client.sendMessage(goalChannel, goalWriter.writeMessage({
    header: { stamp: { sec: 0, nanosec: 0 }, frame_id: scene.fixedFrame },
    pose: { position: { x, y, z: 0 }, orientation },
  }));
  state.goalsSent.push({ x, y, yaw });
}

// Click: a goal there; drag: a goal at the press, heading towards the release.
const canvas = document.getElementById("map");
let press = null;
let pending = null;
canvas.addEventListener("mousedown", (e) => {
  press = [e.offsetX, e.offsetY];
});
canvas.addEventListener("mouseup", (e) => {
  if (!press) return;
  const [x, y] = renderer.view.toWorld(press[0], press[1]);
  const dx = e.offsetX - press[0];
  const dy = press[1] - e.offsetY;
  const yaw = Math.hypot(dx, dy) > 8 ? Math.atan2(dy, dx) : undefined;
  press = null;
  pending = { x, y, yaw };
  sendGoal(x, y, yaw);
});

function frame() {
  if (scene.goal) pending = null;
  renderer.draw(scene, pending);
  plot(document.getElementById("plot-v"), scene.velocity, "#1565c0");
  plot(document.getElementById("plot-heading"), scene.heading, "#6a1b9a");
  const nav = scene.navigation;
  document.getElementById("nav-state").textContent = nav
    ? `navigator: ${NAV_STATES[nav.state] || nav.state}${nav.reason ? ` (${nav.reason})` : ""}`
      + (nav.state >= 1 && nav.state <= 3 ? `, ${nav.distance_remaining.toFixed(2)} m to go` : "")
    : "navigator: -";
  window.requestAnimationFrame(frame);
}
window.requestAnimationFrame(frame);
