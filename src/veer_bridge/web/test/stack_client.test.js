// The bridge against the whole stack (paper case 2, live), as a Foxglove client sees it:
// @foxglove/ws-protocol's client subscribes to /scan, /odom, /tf, /map and /plan and decodes
// each with @foxglove/rosmsg2-serialization from the schema the bridge advertised; the values
// are Veer's (the map as `veer topic echo` prints it, the robot at the world's start); a
// clientPublish of /goal_pose is accepted by the navigator; getParameters returns
// /dwa_controller's alpha; bad input gets its error status while a second client is served.
//
// Needs: `veer` on PATH (colcon test), VEER_REPO_ROOT, the shared world beside the repository
// (skipped, saying so, when absent), NODE_PATH holding the npm packages of web/package-lock.
"use strict";

const { test, before, after } = require("node:test");
const assert = require("node:assert/strict");
const { spawn, execFile } = require("node:child_process");
const fs = require("node:fs");
const net = require("node:net");
const os = require("node:os");
const path = require("node:path");
const WebSocket = require("ws");
const { FoxgloveClient } = require("@foxglove/ws-protocol");
const { parse } = require("@foxglove/rosmsg");
const { MessageReader, MessageWriter } = require("@foxglove/rosmsg2-serialization");

const REPO = process.env.VEER_REPO_ROOT || path.join(__dirname, "..", "..", "..", "..");
const WORLD = path.join(REPO, "..", "shared", "data", "scenarios", "paper_case2.yaml");
const LAUNCH = path.join(REPO, "launch-scripts", "paper_case2.launch.yaml");
const START = { x: 1.0, y: 3.0 };
const GOAL = { x: 9.0, y: 3.0 };
const SKIP = fs.existsSync(WORLD) ? false : `the shared world ${WORLD} is absent`;

// ------------------------------------------------------------------ a DDS domain of our own
// Domains 200..229, one lock file each (created exclusively, holding our pid; a stale one, whose
// pid is gone, is taken over). The C++ and Python tests use 100..199 with flock.
function leaseDomain() {
  for (let i = 0; i < 30; i++) {
    const id = 200 + ((process.pid + i) % 30);
    const file = path.join(os.tmpdir(), `veer-node-test-domain-${id}.lock`);
    try {
      fs.writeFileSync(file, String(process.pid), { flag: "wx" });
      return { id, release: () => fs.rmSync(file, { force: true }) };
    } catch {
      const owner = Number(fs.readFileSync(file, "utf8"));
      let alive = true;
      try {
        process.kill(owner, 0);
      } catch {
        alive = false;
      }
      if (!alive) {
        fs.rmSync(file, { force: true });
        i--;
      }
    }
  }
  throw new Error("no free DDS domain id in 200..229");
}

function freePort() {
  return new Promise((resolve, reject) => {
    const s = net.createServer();
    s.once("error", reject);
    s.listen(0, "127.0.0.1", () => {
      const { port } = s.address();
      s.close(() => resolve(port));
    });
  });
}

async function waitFor(what, predicate, timeoutMs = 60000) {
  const deadline = Date.now() + timeoutMs;
  for (;;) {
    const value = predicate();
    if (value) return value;
    if (Date.now() > deadline) throw new Error(`timed out waiting for ${what}`);
    await new Promise((r) => setTimeout(r, 20));
  }
}

// ------------------------------------------------------------------ a Foxglove client
class Viewer {
  constructor(url) {
    this.channels = new Map(); // topic -> channel
    this.readers = new Map(); // channel id -> MessageReader
    this.messages = new Map(); // topic -> decoded messages
    this.topicOfSubscription = new Map();
    this.statuses = [];
    this.parameterValues = [];
    this.opened = false;
    this.serverInfo = null;
    this.client = new FoxgloveClient({
      ws: new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]),
    });
    this.client.on("open", () => (this.opened = true));
    this.client.on("error", () => {});
    this.client.on("serverInfo", (info) => (this.serverInfo = info));
    this.client.on("status", (s) => this.statuses.push(s));
    this.client.on("parameterValues", (p) => this.parameterValues.push(p));
    this.client.on("advertise", (channels) => {
      for (const c of channels) this.channels.set(c.topic, c);
    });
    this.client.on("unadvertise", (ids) => {
      for (const [topic, c] of this.channels) if (ids.includes(c.id)) this.channels.delete(topic);
    });
    this.client.on("message", ({ subscriptionId, data }) => {
      const topic = this.topicOfSubscription.get(subscriptionId);
      const channel = this.channels.get(topic);
      let reader = this.readers.get(channel.id);
      if (!reader) {
        assert.equal(channel.encoding, "cdr");
        assert.equal(channel.schemaEncoding, "ros2msg");
        reader = new MessageReader(parse(channel.schema, { ros2: true }));
        this.readers.set(channel.id, reader);
      }
      const list = this.messages.get(topic) || [];
      list.push(reader.readMessage(data));
      this.messages.set(topic, list);
    });
  }
  subscribe(topic) {
    const id = this.client.subscribe(this.channels.get(topic).id);
    this.topicOfSubscription.set(id, topic);
  }
  latest(topic) {
    const list = this.messages.get(topic);
    return list && list.length > 0 ? list[list.length - 1] : undefined;
  }
  close() {
    this.client.close();
  }
}

// ------------------------------------------------------------------ the stack
let domain;
let stack;
let stackOutput = "";
let port;
let env;

function veer(args, timeoutMs = 90000) {
  return new Promise((resolve) => {
    execFile("veer", args, { env, timeout: timeoutMs }, (error, stdout, stderr) =>
      resolve({ code: error ? error.code : 0, stdout, stderr }),
    );
  });
}

before(async () => {
  if (SKIP) return;
  domain = leaseDomain();
  port = await freePort();
  env = { ...process.env, ROS_DOMAIN_ID: String(domain.id), ROS_AUTOMATIC_DISCOVERY_RANGE: "LOCALHOST" };
  stack = spawn("veer", ["launch", LAUNCH, `world:=${WORLD}`, `bridge_port:=${port}`], {
    env,
    stdio: ["ignore", "pipe", "pipe"],
    detached: true,
  });
  stack.stdout.on("data", (d) => (stackOutput += d));
  stack.stderr.on("data", (d) => (stackOutput += d));
});

after(async () => {
  if (stack && stack.exitCode === null) {
    const exited = new Promise((r) => stack.once("exit", r));
    process.kill(-stack.pid, "SIGINT");
    const timer = setTimeout(() => process.kill(-stack.pid, "SIGKILL"), 20000);
    await exited;
    clearTimeout(timer);
  }
  if (domain) domain.release();
});

async function connect() {
  const deadline = Date.now() + 90000;
  for (;;) {
    assert.equal(stack.exitCode, null, "the stack exited:\n" + stackOutput.slice(-3000));
    const v = new Viewer(`ws://127.0.0.1:${port}/`);
    try {
      await waitFor("the connection", () => v.opened && v.serverInfo, 2000);
      return v;
    } catch {
      v.close();
      if (Date.now() > deadline) throw new Error("the bridge never answered:\n" + stackOutput.slice(-3000));
    }
  }
}

const near = (a, b, tolerance) => Math.hypot(a.x - b.x, a.y - b.y) <= tolerance;

test("a Foxglove client sees the stack, drives it and reads its parameters", { skip: SKIP }, async () => {
  const viewer = await connect();
  assert.ok(viewer.serverInfo.capabilities.includes("clientPublish"));
  assert.ok(viewer.serverInfo.capabilities.includes("parameters"));
  assert.ok(viewer.serverInfo.capabilities.includes("time"), "the stack runs on sim time");
  const topics = ["/scan", "/odom", "/tf", "/map", "/plan", "/navigation/status"];
  await waitFor("the stack's channels", () => topics.every((t) => viewer.channels.has(t)));
  assert.equal(viewer.channels.get("/scan").schemaName, "sensor_msgs/msg/LaserScan");
  assert.match(viewer.channels.get("/odom").schema, /\n={80}\nMSG: geometry_msgs\/PoseWithCovariance\n/);
  for (const t of topics) viewer.subscribe(t);

  // The values Veer published.
  const scan = await waitFor("a scan", () => viewer.latest("/scan"));
  assert.ok(scan.header.frame_id.length > 0);
  const expected = Math.round((scan.angle_max - scan.angle_min) / scan.angle_increment) + 1;
  assert.ok(Math.abs(scan.ranges.length - expected) <= 1, `${scan.ranges.length} ranges, ${expected} expected`);
  assert.ok(scan.ranges.some((r) => r >= scan.range_min && r <= scan.range_max), "no range within limits");
  const odom = await waitFor("odometry", () => viewer.latest("/odom"));
  assert.equal(odom.header.frame_id, "odom");
  assert.equal(odom.child_frame_id, "base_link");
  // Odometry starts at the odom frame's origin; map -> odom puts it at the world's start.
  assert.ok(near(odom.pose.pose.position, { x: 0, y: 0 }, 0.3), JSON.stringify(odom.pose.pose.position));
  const transform = (parent, child) => {
    for (const m of viewer.messages.get("/tf") || []) {
      const t = m.transforms.find((x) => x.header.frame_id === parent && x.child_frame_id === child);
      if (t) return t;
    }
    return undefined;
  };
  await waitFor("tf odom -> base_link", () => transform("odom", "base_link"));
  const mapFromOdom = await waitFor("tf map -> odom", () => transform("map", "odom"));
  assert.ok(near(mapFromOdom.transform.translation, START, 0.3), JSON.stringify(mapFromOdom.transform));
  const map = await waitFor("the map", () => viewer.latest("/map"));
  assert.equal(map.data.length, map.info.width * map.info.height);
  const echoed = await veer(["topic", "echo", "/map", "nav_msgs/msg/OccupancyGrid", "--once", "--no-arr",
    "--qos-durability", "transient_local", "--qos-reliability", "reliable", "--timeout", "60"]);
  assert.equal(echoed.code, 0, echoed.stderr);
  assert.equal(Number(/width: (\d+)/.exec(echoed.stdout)[1]), map.info.width);
  assert.equal(Number(/height: (\d+)/.exec(echoed.stdout)[1]), map.info.height);
  assert.ok(Math.abs(Number(/resolution: (\S+)/.exec(echoed.stdout)[1]) - map.info.resolution) < 1e-6);

  // getParameters: case 2's weights (Table 1).
  viewer.client.getParameters(["/dwa_controller.alpha"], "alpha");
  const values = await waitFor("parameterValues", () => viewer.parameterValues.find((p) => p.id === "alpha"));
  assert.deepEqual(values.parameters.map((p) => [p.name, p.value]), [["/dwa_controller.alpha", 1.0]]);

  // clientPublish of a goal: the PoseStamped definition as the bridge advertised it (inside
  // /navigation/status's schema), written with rosmsg2-serialization.
  const definitions = parse(viewer.channels.get("/navigation/status").schema, { ros2: true });
  const poseStamped = definitions.find((d) => d.name === "geometry_msgs/msg/PoseStamped" || d.name === "geometry_msgs/PoseStamped");
  assert.ok(poseStamped, "PoseStamped in the status schema");
  const writer = new MessageWriter([poseStamped, ...definitions.filter((d) => d !== poseStamped)]);
  const goalChannel = viewer.client.advertise({
    topic: "/goal_pose",
    encoding: "cdr",
    schemaName: "geometry_msgs/msg/PoseStamped",
  });
  viewer.client.sendMessage(goalChannel, writer.writeMessage({
    header: { stamp: { sec: 0, nanosec: 0 }, frame_id: "map" },
    pose: { position: { x: GOAL.x, y: GOAL.y, z: 0 }, orientation: { x: 0, y: 0, z: 0, w: 1 } },
  }));
  const accepted = await waitFor("the navigator to take the goal", () =>
    (viewer.messages.get("/navigation/status") || []).find(
      (s) => (s.state === 1 || s.state === 2) && near(s.goal.pose.position, GOAL, 1e-6),
    ),
  );
  assert.equal(accepted.goal.header.frame_id, "map");
  const plan = await waitFor("a plan to the goal", () => viewer.latest("/plan"));
  assert.ok(plan.poses.length >= 2);
  assert.ok(near(plan.poses[plan.poses.length - 1].pose.position, GOAL, 1.0));
  const rejected = (viewer.messages.get("/navigation/status") || []).filter((s) => s.state === 7);
  assert.deepEqual(rejected, [], "no goal rejected");
  viewer.close();
});

test("bad input gets an error status and a second client is still served", { skip: SKIP }, async () => {
  const served = await connect();
  await waitFor("/odom", () => served.channels.has("/odom"));
  served.subscribe("/odom");
  await waitFor("odometry for the second client", () => served.latest("/odom"));

  const statuses = [];
  const bad = new WebSocket(`ws://127.0.0.1:${port}/`, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
  bad.on("message", (data, isBinary) => {
    if (isBinary) return;
    const m = JSON.parse(data.toString());
    if (m.op === "status") statuses.push(m);
  });
  await new Promise((resolve, reject) => {
    bad.once("open", resolve);
    bad.once("error", reject);
  });
  const inputs = [
    ["{oops", /malformed JSON/],
    [JSON.stringify({ op: "teleport" }), /unknown op 'teleport'/],
    [JSON.stringify({ op: "subscribe", subscriptions: [{ id: 1, channelId: 987654 }] }), /unknown channel id 987654/],
    [JSON.stringify({ op: "unsubscribe", subscriptionIds: [4242] }), /unknown subscription id 4242/],
    [Buffer.from([1, 2]), /2 bytes/],
    [Buffer.from([1, 9, 0, 0, 0, 0, 1, 0, 0]), /client channel 9/],
    ["x".repeat(17 << 20), /over the limit/],
    [JSON.stringify({ op: "advertise", channels: [{ id: 3, topic: "/x", encoding: "cdr", schemaName: "no_pkg/msg/Nothing" }] }),
      /unknown message type 'no_pkg\/msg\/Nothing'/],
    [JSON.stringify({ op: "getParameters", parameterNames: ["alpha"], id: "g" }), /not of the form \/node\.parameter/],
  ];
  for (const [input, expected] of inputs) {
    const before = statuses.length;
    bad.send(input);
    await waitFor(`the status for ${String(input).slice(0, 60)}`, () => statuses.length > before, 20000);
    const status = statuses[statuses.length - 1];
    assert.equal(status.level, 2);
    assert.match(status.message, expected);
  }
  assert.equal(bad.readyState, WebSocket.OPEN, "the bad client is still connected");
  const count = served.messages.get("/odom").length;
  await waitFor("more odometry for the second client", () => served.messages.get("/odom").length > count + 5);
  bad.close();
  served.close();
});
