// The built-in view in headless Chromium (Debian's chromium, driven by puppeteer-core) against
// paper case 2 live: the page the bridge serves draws the map, the robot and the scan (read from
// the page's own state, window.veerView, not by sleeping); its screenshot is saved under the
// test's output (VEER_TEST_OUTPUT: live_view.png, and live_view_driving.png once the robot
// drives to the goal); the robot's footprint is drawn where /odom (with tf's
// map -> odom) puts it; a click on the map sends a goal that the navigator accepts.
//
// Skipped, saying so, without the shared world or without a chromium executable.
"use strict";

const { test, before, after } = require("node:test");
const assert = require("node:assert/strict");
const { execFileSync } = require("node:child_process");
const fs = require("node:fs");
const path = require("node:path");
const puppeteer = require("puppeteer-core");
const { MISSING_WORLD, Stack, waitFor, near, transform } = require("./support.js");

function findChromium() {
  for (const name of ["chromium", "chromium-browser"]) {
    try {
      return execFileSync("sh", ["-c", `command -v ${name}`]).toString().trim();
    } catch {
      // not this one
    }
  }
  return "";
}

const CHROMIUM = findChromium();
const SKIP = MISSING_WORLD || (CHROMIUM ? false : "no chromium executable (Debian: apt-get install chromium)");
const OUTPUT = process.env.VEER_TEST_OUTPUT || path.join(__dirname, "..", "..", "..", "..", "build", "veer_bridge", "test_output");
const GOAL = { x: 9.0, y: 3.0 };
const stack = new Stack();
let browser;

// page.waitForFunction, failing with what the page knew.
async function waitOnPage(page, what, fn) {
  try {
    return await page.waitForFunction(fn, { timeout: 60000, polling: 50 });
  } catch (e) {
    const known = await page.evaluate(() => {
      const v = window.veerView;
      if (!v) return "no window.veerView";
      const s = v.scene;
      return JSON.stringify({ connected: v.connected, channels: v.channels, messages: v.messages,
        drawn: v.drawn, plan: s.plan.length, trail: s.trail.length, markers: [...s.markers.keys()],
        navigation: s.navigation && { state: s.navigation.state, reason: s.navigation.reason },
        goalsSent: v.goalsSent, errors: v.errors });
    });
    throw new Error(`${what}: ${e.message}; the page: ${known}`);
  }
}

before(async () => {
  if (SKIP) return;
  await stack.start();
  browser = await puppeteer.launch({
    executablePath: CHROMIUM,
    headless: true,
    args: ["--no-sandbox", "--disable-gpu", "--window-size=1300,720"],
  });
});
after(async () => {
  if (browser) await browser.close();
  await stack.stop();
});

test("the page draws the map, the robot where /odom says and the scan; a click sends a goal", { skip: SKIP }, async () => {
  const probe = await stack.connect(); // also waits until the bridge answers
  const page = await browser.newPage();
  await page.setViewport({ width: 1300, height: 720 });
  const pageErrors = [];
  page.on("pageerror", (e) => pageErrors.push(String(e)));
  const response = await page.goto(`http://127.0.0.1:${stack.port}/`);
  assert.equal(response.status(), 200);
  await waitOnPage(page, "the map, the robot and the scan drawn",
    () => window.veerView && window.veerView.connected && window.veerView.drawn.map &&
      window.veerView.drawn.robot && window.veerView.drawn.scanPoints > 100);
  fs.mkdirSync(OUTPUT, { recursive: true });
  const shot = path.join(OUTPUT, "live_view.png");
  await page.screenshot({ path: shot });
  assert.ok(fs.statSync(shot).size > 10000, "a screenshot with content");

  // Where /odom and map -> odom put the robot (it stands still until a goal comes).
  await waitFor("/odom and tf", () => probe.channels.has("/odom") && probe.channels.has("/tf"));
  probe.subscribe("/odom");
  probe.subscribe("/tf");
  const odom = await waitFor("odometry", () => probe.latest("/odom"));
  const mapFromOdom = await waitFor("map -> odom", () => transform(probe, "map", "odom"));
  const t = mapFromOdom.transform;
  const yaw = 2 * Math.atan2(t.rotation.z, t.rotation.w);
  const p = odom.pose.pose.position;
  const expected = { x: t.translation.x + Math.cos(yaw) * p.x - Math.sin(yaw) * p.y,
    y: t.translation.y + Math.sin(yaw) * p.x + Math.cos(yaw) * p.y };
  const drawn = await page.evaluate(({ x, y }) => {
    const v = window.veerView;
    const [px, py] = v.view.toCanvas(x, y);
    // A point of the footprint off the heading line: 0.15 m behind and 0.1 m left of the centre.
    const r = v.scene.robot;
    const [qx, qy] = v.view.toCanvas(r.x - 0.15 * Math.cos(r.yaw) - 0.1 * Math.sin(r.yaw),
      r.y - 0.15 * Math.sin(r.yaw) + 0.1 * Math.cos(r.yaw));
    const ctx = document.getElementById("map").getContext("2d");
    return { expectedPixel: [px, py], robotPixel: v.drawn.robotPixel, robot: r, scale: v.view.scale,
      footprintColor: Array.from(ctx.getImageData(Math.round(qx), Math.round(qy), 1, 1).data) };
  }, expected);
  assert.ok(near(drawn.robot, expected, 0.05), `page ${JSON.stringify(drawn.robot)}, /odom ${JSON.stringify(expected)}`);
  const dx = drawn.robotPixel[0] - drawn.expectedPixel[0];
  const dy = drawn.robotPixel[1] - drawn.expectedPixel[1];
  assert.ok(Math.hypot(dx, dy) <= 3, `footprint drawn ${Math.hypot(dx, dy).toFixed(1)} px from /odom's pose`);
  const [r, g, b] = drawn.footprintColor;
  assert.ok(b > 150 && r < 100, `the footprint's colour at the robot: ${drawn.footprintColor}`);

  // A click at the world's goal: the navigator takes it.
  const canvas = await page.$("#map");
  const box = await canvas.boundingBox();
  const [gx, gy] = await page.evaluate(({ x, y }) => window.veerView.view.toCanvas(x, y), GOAL);
  await page.mouse.click(box.x + gx, box.y + gy);
  const accepted = await waitOnPage(page, "the navigator to take the clicked goal", () => {
    const n = window.veerView.scene.navigation;
    return n && (n.state === 1 || n.state === 2 || n.state === 4) && window.veerView.goalsSent.length === 1
      ? { state: n.state, x: n.goal.pose.position.x, y: n.goal.pose.position.y } : null;
  });
  const goal = await accepted.jsonValue();
  const pixel = 1 / drawn.scale;
  assert.ok(near(goal, GOAL, 2 * pixel), `goal ${JSON.stringify(goal)} for a click at ${JSON.stringify(GOAL)}`);
  // Driving: the plan, the controller's markers and the trail on the page.
  // (A trail a metre long: a loaded machine's browser may get few of the poses, the bridge
  // dropping what a slow client cannot take.)
  await waitOnPage(page, "the plan, the controller's candidate lines and the trail",
    () => {
      const s = window.veerView.scene;
      const t = s.trail;
      return s.plan.length > 1 && t.length > 1 &&
        Math.hypot(t[t.length - 1][0] - t[0][0], t[t.length - 1][1] - t[0][1]) > 1.0 &&
        s.markers.has("/dwa/trajectories") && window.veerView.drawn.markerLines > 50;
    });
  await page.screenshot({ path: path.join(OUTPUT, "live_view_driving.png") });
  const errors = await page.evaluate(() => window.veerView.errors);
  assert.deepEqual(errors, []);
  assert.deepEqual(pageErrors, []);
  probe.close();
});
