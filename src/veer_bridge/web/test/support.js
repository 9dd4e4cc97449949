// What the bridge's Node.js tests share: a DDS domain of their own, a free port, waiting on
// conditions with deadlines, a Foxglove client that decodes what it receives from the advertised
// schemas, and paper case 2 launched with the bridge (or only a domain, for tests that start
// their own processes).
"use strict";

const assert = require("node:assert/strict");
const { spawn, execFile } = require("node:child_process");
const fs = require("node:fs");
const net = require("node:net");
const os = require("node:os");
const path = require("node:path");
const WebSocket = require("ws");
const { FoxgloveClient } = require("@foxglove/ws-protocol");
const { parse } = require("@foxglove/rosmsg");
const { MessageReader } = require("@foxglove/rosmsg2-serialization");

const REPO = process.env.VEER_REPO_ROOT || path.join(__dirname, "..", "..", "..", "..");
const WORLD = path.join(REPO, "..", "shared", "data", "scenarios", "paper_case2.yaml");
const LAUNCH = path.join(REPO, "launch-scripts", "paper_case2.launch.yaml");
const MISSING_WORLD = fs.existsSync(WORLD) ? false : `the shared world ${WORLD} is absent`;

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
    this.times = []; // the time frames' timestamps (ns)
    this.receiveTimes = new Map(); // topic -> the message data frames' receive times (ns)
    this.client.on("time", ({ timestamp }) => this.times.push(timestamp));
    this.client.on("message", ({ subscriptionId, timestamp, data }) => {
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
      const times = this.receiveTimes.get(topic) || [];
      times.push(timestamp);
      this.receiveTimes.set(topic, times);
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
// paper_case2.launch.yaml with the bridge on a free port, on a domain of its own.
class Stack {
  // A domain and a port of its own, without launching anything.
  async lease() {
    this.domain = leaseDomain();
    this.port = await freePort();
    this.env = { ...process.env, ROS_DOMAIN_ID: String(this.domain.id), ROS_AUTOMATIC_DISCOVERY_RANGE: "LOCALHOST" };
  }

  async start() {
    this.domain = leaseDomain();
    this.port = await freePort();
    this.output = "";
    this.env = { ...process.env, ROS_DOMAIN_ID: String(this.domain.id), ROS_AUTOMATIC_DISCOVERY_RANGE: "LOCALHOST" };
    this.process = spawn("veer", ["launch", LAUNCH, `world:=${WORLD}`, `bridge_port:=${this.port}`], {
      env: this.env,
      stdio: ["ignore", "pipe", "pipe"],
      detached: true,
    });
    this.process.stdout.on("data", (d) => (this.output += d));
    this.process.stderr.on("data", (d) => (this.output += d));
  }

  async stop() {
    if (this.process && this.process.exitCode === null) {
      const exited = new Promise((r) => this.process.once("exit", r));
      process.kill(-this.process.pid, "SIGINT");
      const timer = setTimeout(() => process.kill(-this.process.pid, "SIGKILL"), 20000);
      await exited;
      clearTimeout(timer);
    }
    if (this.domain) this.domain.release();
  }

  url() {
    return `ws://127.0.0.1:${this.port}/`;
  }

  // Runs `veer ARGS` on the stack's domain.
  veer(args, timeoutMs = 90000) {
    return new Promise((resolve) => {
      execFile("veer", args, { env: this.env, timeout: timeoutMs }, (error, stdout, stderr) =>
        resolve({ code: error ? error.code : 0, stdout, stderr }),
      );
    });
  }

  // A connected Viewer, once the bridge answers.
  async connect() {
    const deadline = Date.now() + 90000;
    for (;;) {
      assert.equal(this.process.exitCode, null, "the stack exited:\n" + this.output.slice(-3000));
      const v = new Viewer(this.url());
      try {
        await waitFor("the connection", () => v.opened && v.serverInfo, 2000);
        return v;
      } catch {
        v.close();
        if (Date.now() > deadline) throw new Error("the bridge never answered:\n" + this.output.slice(-3000));
      }
    }
  }
}

const near = (a, b, tolerance) => Math.hypot(a.x - b.x, a.y - b.y) <= tolerance;

// The latest transform parent -> child the viewer received on /tf.
function transform(viewer, parent, child) {
  const messages = viewer.messages.get("/tf") || [];
  for (let k = messages.length - 1; k >= 0; k--) {
    const t = messages[k].transforms.find((x) => x.header.frame_id === parent && x.child_frame_id === child);
    if (t) return t;
  }
  return undefined;
}

module.exports = { REPO, WORLD, MISSING_WORLD, LAUNCH, Stack, Viewer, waitFor, near, transform };
