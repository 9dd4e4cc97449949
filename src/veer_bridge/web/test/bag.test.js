// `veer bag record | info | play` checked against a reader no one here wrote (@mcap/core, with
// fzstd for the chunks) and against Veer's own tools: a recording of `veer topic pub` holds
// exactly what was published (the bytes as @foxglove/rosmsg2-serialization writes them, with
// Fast DDS's padding); a
// recording of the paper's case 2 run in lockstep holds its topics, every scan decoding from
// the bag's own schema; playing a bag reaches `veer topic echo`; a recorder killed with SIGKILL
// leaves a bag that opens with the messages of its complete chunks; a truncated file gets a
// warning and a corrupt one an error, each naming the file and the offset.
"use strict";

const { test, before, after } = require("node:test");
const assert = require("node:assert/strict");
const { spawn } = require("node:child_process");
const fs = require("node:fs");
const os = require("node:os");
const path = require("node:path");
const { McapIndexedReader, McapStreamReader } = require("@mcap/core");
const fzstd = require("fzstd");
const { parse } = require("@foxglove/rosmsg");
const { MessageReader, MessageWriter } = require("@foxglove/rosmsg2-serialization");
const { REPO, WORLD, MISSING_WORLD, Stack, waitFor } = require("./support.js");

const decompressHandlers = { zstd: (buffer, size) => fzstd.decompress(buffer, new Uint8Array(Number(size))) };
const stack = new Stack(); // its domain and `veer` runner; no stack is launched here
let work;

before(async () => {
  await stack.lease();
  work = fs.mkdtempSync(path.join(os.tmpdir(), "veer-bag-test-"));
});
after(async () => {
  await stack.stop();
  if (work) fs.rmSync(work, { recursive: true, force: true });
});

// Starts `veer ARGS`, resolving once its output matches `ready`.
async function startVeer(args, ready) {
  const p = spawn("veer", args, { env: stack.env, stdio: ["ignore", "pipe", "pipe"] });
  p.output = "";
  p.stdout.on("data", (d) => (p.output += d));
  p.stderr.on("data", (d) => (p.output += d));
  p.exited = new Promise((resolve) => p.once("exit", (code, signal) => resolve({ code, signal })));
  await waitFor(`veer ${args[0]} ${args[1]} to start`, () => ready.test(p.output) || p.exitCode !== null, 60000);
  assert.equal(p.exitCode, null, p.output);
  return p;
}

async function indexedReader(file) {
  const data = fs.readFileSync(file);
  const readable = { size: async () => BigInt(data.length), read: async (o, n) => data.subarray(Number(o), Number(o + n)) };
  return McapIndexedReader.Initialize({ readable, decompressHandlers });
}

function streamMessages(file) {
  const reader = new McapStreamReader({ decompressHandlers });
  reader.append(fs.readFileSync(file));
  const messages = [];
  for (;;) {
    let record;
    try {
      record = reader.nextRecord();
    } catch (e) {
      return { messages, error: e };
    }
    if (!record) return { messages, done: reader.done() };
    if (record.type === "Message") messages.push(record);
  }
}

const PROBES = 40;

async function recordProbes(dir, kill) {
  const recorder = await startVeer(["bag", "record", "-o", dir, "/bag_probe"], /Recording to/);
  const pub = stack.veer(["topic", "pub", "/bag_probe", "std_msgs/msg/String", "{data: probe}", "-r", "20",
    "-t", String(PROBES)]);
  if (kill) {
    // Once a chunk (half a second) has been written, kill it mid-way.
    // The first chunk on disk: its record names its compression, "zstd".
    await waitFor("a chunk on disk", () => {
      const file = path.join(dir, `${path.basename(dir)}_0.mcap`);
      return fs.existsSync(file) && fs.readFileSync(file).includes("zstd");
    }, 30000);
    await new Promise((r) => setTimeout(r, 300));
    recorder.kill("SIGKILL");
    await recorder.exited;
    await pub;
    return recorder;
  }
  const published = await pub;
  assert.equal(published.code, 0, published.stderr);
  await new Promise((r) => setTimeout(r, 300));
  recorder.kill("SIGINT");
  const { code } = await recorder.exited;
  assert.equal(code, 0, recorder.output);
  assert.match(recorder.output, new RegExp(`Recorded ${PROBES} messages`));
  return recorder;
}

test("a recording holds exactly what was published, as @mcap/core reads it", async () => {
  const dir = path.join(work, "probe");
  await recordProbes(dir, false);
  const meta = fs.readFileSync(path.join(dir, "metadata.yaml"), "utf8");
  assert.match(meta, /storage_identifier: mcap/);
  assert.match(meta, new RegExp(`message_count: ${PROBES}`));
  assert.match(meta, /type: std_msgs\/msg\/String/);
  const reader = await indexedReader(path.join(dir, "probe_0.mcap"));
  assert.equal(reader.header.profile, "ros2");
  const channel = [...reader.channelsById.values()][0];
  const schema = reader.schemasById.get(channel.schemaId);
  assert.equal(channel.topic, "/bag_probe");
  assert.equal(channel.messageEncoding, "cdr");
  assert.equal(schema.name, "std_msgs/msg/String");
  assert.equal(schema.encoding, "ros2msg");
  assert.equal(reader.statistics.messageCount, BigInt(PROBES));
  const messages = [];
  for await (const m of reader.readMessages()) messages.push(m);
  assert.equal(messages.length, PROBES);
  // The bytes as rosmsg2-serialization writes the message, then Fast DDS's padding to a
  // multiple of 4 (zeros).
  const definitions = parse(new TextDecoder().decode(schema.data), { ros2: true });
  const expected = Buffer.from(new MessageWriter(definitions).writeMessage({ data: "probe" }));
  const recorded = Buffer.from(messages[0].data);
  assert.deepEqual(recorded.subarray(0, expected.length), expected);
  assert.equal(recorded.length, Math.ceil(expected.length / 4) * 4);
  assert.ok(recorded.subarray(expected.length).every((b) => b === 0));
  assert.equal(new MessageReader(definitions).readMessage(recorded).data, "probe");
  assert.ok(messages.every((m, k) => k === 0 || m.logTime >= messages[k - 1].logTime));

  const info = await stack.veer(["bag", "info", dir]);
  assert.equal(info.code, 0, info.stderr);
  assert.match(info.stdout, new RegExp(`Messages: +${PROBES}\\n`));
  assert.match(info.stdout, /Topic: \/bag_probe \| Type: std_msgs\/msg\/String \| Count: 40/);

  // Played back (in a loop, whenever echo's subscription matches) into veer topic echo.
  const echo = stack.veer(["topic", "echo", "/bag_probe", "std_msgs/msg/String", "--once", "--timeout", "60"]);
  const play = await startVeer(["bag", "play", dir, "--rate", "4", "--loop"], /Playing 40 messages/);
  const echoed = await echo;
  assert.equal(echoed.code, 0, echoed.stderr + play.output);
  assert.match(echoed.stdout, /data: probe/);
  play.kill("SIGINT");
  const played = await play.exited;
  assert.equal(played.code, 0, play.output);
  assert.match(play.output, /Played \d+ messages/);
});

test("a recorder killed with SIGKILL leaves a bag that opens up to its last complete chunk", async () => {
  const dir = path.join(work, "killed");
  const recorder = await recordProbes(dir, true);
  assert.ok(!fs.existsSync(path.join(dir, "metadata.yaml")), "no metadata.yaml after SIGKILL");
  const file = path.join(dir, "killed_0.mcap");
  const stream = streamMessages(file);
  assert.ok(stream.messages.length >= 1 && stream.messages.length < PROBES, `${stream.messages.length} messages`);
  const info = await stack.veer(["bag", "info", dir]);
  assert.equal(info.code, 0, info.stderr + recorder.output);
  assert.match(info.stdout, new RegExp(`Messages: +${stream.messages.length}\\n`));
  assert.match(info.stderr, new RegExp(`${file.replace(/[.*+?^${}()|[\]\\]/g, "\\$&")}: truncated at offset \\d+`));
});

test("a truncated file is read up to the cut, a corrupt one is an error naming file and offset", async () => {
  const dir = path.join(work, "probe");
  const file = path.join(dir, "probe_0.mcap");
  const data = fs.readFileSync(file);
  const truncated = path.join(work, "truncated.mcap");
  fs.writeFileSync(truncated, data.subarray(0, Math.floor(data.length * 0.6)));
  const t = await stack.veer(["bag", "info", truncated]);
  assert.equal(t.code, 0, t.stderr);
  assert.match(t.stderr, /truncated\.mcap: truncated at offset \d+/);
  const corrupt = Buffer.from(data);
  // The first chunk's compressed records: they start after its compression ("zstd") and
  // their 8-byte size.
  const records = corrupt.indexOf("zstd") + 4 + 8;
  for (let k = records + 5; k < records + 15; k++) corrupt[k] ^= 0x5a;
  const corruptFile = path.join(work, "corrupt.mcap");
  fs.writeFileSync(corruptFile, corrupt);
  const c = await stack.veer(["bag", "info", corruptFile]);
  assert.equal(c.code, 1, c.stdout + c.stderr);
  assert.match(c.stderr, /corrupt\.mcap: offset \d+: /);
  const notMcap = path.join(work, "not.mcap");
  fs.writeFileSync(notMcap, "hello");
  const n = await stack.veer(["bag", "info", notMcap]);
  assert.equal(n.code, 1);
  assert.match(n.stderr, /not\.mcap: offset 0: not an MCAP file/);
});

test("a recording of paper case 2 in lockstep holds its topics, every scan decoding from the bag's schema",
  { skip: MISSING_WORLD }, async () => {
    const dir = path.join(work, "case2");
    const recorder = await startVeer(["bag", "record", "-o", dir, "-a"], /Recording to/);
    const run = await stack.veer(["scenario", "run", WORLD, "--dds", "--no-report", "--quiet",
      "--params", path.join(REPO, "params", "robot_paper.yaml"), path.join(REPO, "params", "paper_case2.yaml"),
      "--out", path.join(work, "case2_run")], 600000);
    assert.equal(run.code, 0, run.stderr);
    await new Promise((r) => setTimeout(r, 500));
    recorder.kill("SIGINT");
    const { code } = await recorder.exited;
    assert.equal(code, 0, recorder.output);
    const reader = await indexedReader(path.join(dir, "case2_0.mcap"));
    const byTopic = new Map([...reader.channelsById.values()].map((c) => [c.topic, c]));
    for (const topic of ["/scan", "/odom", "/tf", "/clock", "/cmd_vel"]) assert.ok(byTopic.has(topic), `no ${topic}`);
    const counts = reader.statistics.channelMessageCounts;
    const scanChannel = byTopic.get("/scan");
    assert.ok(counts.get(scanChannel.id) > 10n, "scans recorded");
    const scanSchema = reader.schemasById.get(scanChannel.schemaId);
    const scanReader = new MessageReader(parse(new TextDecoder().decode(scanSchema.data), { ros2: true }));
    let scans = 0;
    for await (const m of reader.readMessages({ topics: ["/scan"] })) {
      const scan = scanReader.readMessage(m.data);
      const n = Math.round((scan.angle_max - scan.angle_min) / scan.angle_increment) + 1;
      assert.ok(Math.abs(scan.ranges.length - n) <= 1);
      scans++;
    }
    assert.equal(BigInt(scans), counts.get(scanChannel.id));
    const info = await stack.veer(["bag", "info", dir]);
    assert.equal(info.code, 0, info.stderr);
    assert.match(info.stdout, new RegExp(`Topic: /scan \\| Type: sensor_msgs/msg/LaserScan \\| Count: ${scans} `));
  });
