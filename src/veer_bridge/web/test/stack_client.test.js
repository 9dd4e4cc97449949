// The bridge against the whole stack (paper case 2, live), as a Foxglove client sees it:
// @foxglove/ws-protocol's client subscribes to /scan, /odom, /tf, /map and /plan and decodes
// each with @foxglove/rosmsg2-serialization from the schema the bridge advertised; the values
// are Veer's (the map as `veer topic echo` prints it, the robot at the world's start); a
// clientPublish of /goal_pose is accepted by the navigator; getParameters returns
// /dwa_controller's alpha and setParameters changes it (or reports the node's refusal); bad input
// gets its error status while a second client is served; a
// topic of another process is advertised while it has a publisher and unadvertised after.
//
// Needs: `veer` on PATH (colcon test), VEER_REPO_ROOT, the shared world beside the repository
// (skipped, saying so, when absent), NODE_PATH holding the npm packages of web/package-lock.
"use strict";

const { test, before, after } = require("node:test");
const assert = require("node:assert/strict");
const WebSocket = require("ws");
const { FoxgloveClient } = require("@foxglove/ws-protocol");
const { parse } = require("@foxglove/rosmsg");
const { MessageWriter } = require("@foxglove/rosmsg2-serialization");
const { MISSING_WORLD, Stack, waitFor, near, transform } = require("./support.js");

const START = { x: 1.0, y: 3.0 };
const GOAL = { x: 9.0, y: 3.0 };
const SKIP = MISSING_WORLD;
const stack = new Stack();

before(async () => {
  if (!SKIP) await stack.start();
});
after(() => stack.stop());

test("a Foxglove client sees the stack, drives it and reads its parameters", { skip: SKIP }, async () => {
  const viewer = await stack.connect();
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
  // Sim time: time frames that move forward, and receive times on the same clock as the
  // messages' stamps.
  await waitFor("time frames", () => viewer.times.length >= 10);
  const times = viewer.times.slice(0, 10);
  assert.ok(times.every((t, k) => k === 0 || t >= times[k - 1]), "time frames go forward");
  assert.ok(times[9] > times[0], "time frames move");
  const odomList = viewer.messages.get("/odom");
  const last = odomList[odomList.length - 1];
  const received = viewer.receiveTimes.get("/odom")[odomList.length - 1];
  const stamp = BigInt(last.header.stamp.sec) * 1000000000n + BigInt(last.header.stamp.nanosec);
  const lag = Number(received - stamp) / 1e9;
  assert.ok(lag >= 0 && lag < 2, `/odom received ${lag} s after its stamp (sim time)`);
  assert.equal(odom.header.frame_id, "odom");
  assert.equal(odom.child_frame_id, "base_link");
  // Odometry starts at the odom frame's origin; map -> odom puts it at the world's start.
  assert.ok(near(odom.pose.pose.position, { x: 0, y: 0 }, 0.3), JSON.stringify(odom.pose.pose.position));
  await waitFor("tf odom -> base_link", () => transform(viewer, "odom", "base_link"));
  const mapFromOdom = await waitFor("tf map -> odom", () => transform(viewer, "map", "odom"));
  assert.ok(near(mapFromOdom.transform.translation, START, 0.3), JSON.stringify(mapFromOdom.transform));
  const map = await waitFor("the map", () => viewer.latest("/map"));
  assert.equal(map.data.length, map.info.width * map.info.height);
  const echoed = await stack.veer(["topic", "echo", "/map", "nav_msgs/msg/OccupancyGrid", "--once", "--no-arr",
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

  // setParameters through the node's service: a value it takes, and one it refuses (its reason
  // comes back as an error status); every parameter of every node with no names.
  viewer.client.setParameters([{ name: "/dwa_controller.alpha", value: 0.9, type: "float64" }], "set");
  const set = await waitFor("the set's parameterValues", () => viewer.parameterValues.find((p) => p.id === "set"));
  assert.deepEqual(set.parameters.map((p) => [p.name, p.value]), [["/dwa_controller.alpha", 0.9]]);
  const errorsBefore = viewer.statuses.filter((s) => s.level === 2).length;
  viewer.client.setParameters([{ name: "/dwa_controller.alpha", value: "fast" }], "refused");
  await waitFor("the refusal", () => viewer.parameterValues.find((p) => p.id === "refused"));
  const refusal = viewer.statuses.filter((s) => s.level === 2).slice(errorsBefore);
  assert.equal(refusal.length, 1, JSON.stringify(refusal));
  assert.match(refusal[0].message, /^setParameters: \/dwa_controller\.alpha: /);
  viewer.client.getParameters([], "all");
  const all = await waitFor("every parameter", () => viewer.parameterValues.find((p) => p.id === "all"), 90000);
  const names = all.parameters.map((p) => p.name);
  assert.ok(names.includes("/dwa_controller.alpha") && names.includes("/navigator.xy_goal_tolerance"), names.join(" "));
  viewer.close();
});

test("bad input gets an error status and a second client is still served", { skip: SKIP }, async () => {
  const served = await stack.connect();
  await waitFor("/odom", () => served.channels.has("/odom"));
  served.subscribe("/odom");
  await waitFor("odometry for the second client", () => served.latest("/odom"));

  const statuses = [];
  const bad = new WebSocket(stack.url(), [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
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

test("a topic of another process is advertised while it has a publisher and unadvertised after", { skip: SKIP }, async () => {
  const viewer = await stack.connect();
  const publisher = stack.veer(["topic", "pub", "/bridge_probe", "std_msgs/msg/String", "{data: probe}",
    "-r", "10", "-t", "40"]);
  const channel = await waitFor("/bridge_probe advertised", () => viewer.channels.get("/bridge_probe"));
  assert.equal(channel.schemaName, "std_msgs/msg/String");
  assert.equal(channel.schemaEncoding, "ros2msg");
  viewer.subscribe("/bridge_probe");
  const message = await waitFor("a message on /bridge_probe", () => viewer.latest("/bridge_probe"));
  assert.equal(message.data, "probe");
  const done = await publisher;
  assert.equal(done.code, 0, done.stderr);
  await waitFor("/bridge_probe unadvertised", () => !viewer.channels.has("/bridge_probe"), 30000);
  viewer.close();
});
