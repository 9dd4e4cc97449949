// Drawing the scene top-down on a canvas, and the two plots. `View` maps the fixed frame's
// metres to canvas pixels (x right, y up), fitted to the map (or to 10 m around the robot
// until a map comes).
import { compose, yawOf } from "./scene.js";

export class View {
  constructor(canvas) {
    this.canvas = canvas;
    this.scale = 50;
    this.x0 = 0;
    this.y0 = 0;
  }

  fit(scene) {
    const { width, height } = this.canvas;
    let bounds;
    if (scene.map) {
      const i = scene.map.info;
      const o = i.origin.position;
      bounds = [o.x, o.y, o.x + i.width * i.resolution, o.y + i.height * i.resolution];
    } else {
      const r = scene.robot || { x: 0, y: 0 };
      bounds = [r.x - 5, r.y - 5, r.x + 5, r.y + 5];
    }
    const w = bounds[2] - bounds[0];
    const h = bounds[3] - bounds[1];
    this.scale = 0.96 * Math.min(width / w, height / h);
    this.x0 = bounds[0] - (width / this.scale - w) / 2;
    this.y0 = bounds[1] - (height / this.scale - h) / 2;
  }

  toCanvas(x, y) {
    return [(x - this.x0) * this.scale, this.canvas.height - (y - this.y0) * this.scale];
  }

  toWorld(px, py) {
    return [px / this.scale + this.x0, (this.canvas.height - py) / this.scale + this.y0];
  }
}

// An OccupancyGrid as an image: `color(value)` gives [r, g, b, a] for one cell.
function gridImage(grid, color) {
  const { width, height } = grid.info;
  const canvas = document.createElement("canvas");
  canvas.width = width;
  canvas.height = height;
  const ctx = canvas.getContext("2d");
  const image = ctx.createImageData(width, height);
  for (let row = 0; row < height; row++) {
    for (let col = 0; col < width; col++) {
      const c = color(grid.data[row * width + col]);
      const k = 4 * ((height - 1 - row) * width + col);
      image.data[k] = c[0];
      image.data[k + 1] = c[1];
      image.data[k + 2] = c[2];
      image.data[k + 3] = c[3];
    }
  }
  ctx.putImageData(image, 0, 0);
  return canvas;
}

const mapColor = (v) => (v < 0 ? [190, 190, 190, 255] : v >= 65 ? [20, 20, 20, 255] : [255, 255, 255, 255]);
const costColor = (v) => (v <= 0 ? [0, 0, 0, 0] : [200, 0, 160, Math.round(40 + 1.6 * Math.min(v, 100))]);

export class Renderer {
  constructor(canvas) {
    this.view = new View(canvas);
    this.ctx = canvas.getContext("2d");
    this.images = new Map(); // color function -> {grid, canvas}: the last image of each kind
    this.lines = new Map(); // "style|width" -> segment end points, for one frame
    // What the last frame drew (read by tests): the map, the robot (its centre's pixel), the
    // scan points, the marker lines.
    this.drawn = { map: false, robot: false, scanPoints: 0, robotPixel: null, markerLines: 0 };
  }

  image(grid, color) {
    let image = this.images.get(color);
    if (!image || image.grid !== grid) {
      image = { grid, canvas: gridImage(grid, color) };
      this.images.set(color, image);
    }
    return image.canvas;
  }

  // Draws a grid where its frame is now: image pixel (u, v), row 0 at the top, is the cell at
  // origin + (u, height - v) * resolution of the grid's frame.
  grid(scene, grid, color) {
    const i = grid.info;
    const frame = scene.poseOf(grid.header.frame_id || scene.fixedFrame);
    if (!frame) return false;
    const o = compose(frame, { x: i.origin.position.x, y: i.origin.position.y, yaw: yawOf(i.origin.orientation) });
    const k = i.resolution * this.view.scale;
    const c = Math.cos(o.yaw);
    const s = Math.sin(o.yaw);
    const h = i.height * i.resolution;
    const e = (o.x - s * h - this.view.x0) * this.view.scale;
    const f = this.view.canvas.height - (o.y + c * h - this.view.y0) * this.view.scale;
    this.ctx.save();
    this.ctx.setTransform(c * k, -s * k, s * k, c * k, e, f);
    this.ctx.imageSmoothingEnabled = false;
    this.ctx.drawImage(this.image(grid, color), 0, 0);
    this.ctx.restore();
    return true;
  }

  polyline(points, style, width) {
    if (points.length < 2) return;
    const ctx = this.ctx;
    ctx.strokeStyle = style;
    ctx.lineWidth = width;
    ctx.beginPath();
    points.forEach(([x, y], k) => {
      const [px, py] = this.view.toCanvas(x, y);
      if (k === 0) ctx.moveTo(px, py);
      else ctx.lineTo(px, py);
    });
    ctx.stroke();
  }

  marker(scene, m) {
    const frame = scene.poseOf(m.header.frame_id || scene.fixedFrame);
    if (!frame) return;
    const pose = compose(frame, { x: m.pose.position.x, y: m.pose.position.y, yaw: yawOf(m.pose.orientation) });
    const place = (p) => {
      const q = compose(pose, { x: p.x, y: p.y, yaw: 0 });
      return [q.x, q.y];
    };
    const rgba = (c) => `rgba(${Math.round(c.r * 255)}, ${Math.round(c.g * 255)}, ${Math.round(c.b * 255)}, ${c.a})`;
    const color = rgba(m.color);
    const width = Math.max(1, (m.scale.x || 0.02) * this.view.scale);
    const ctx = this.ctx;
    // A line's colour: its first point's (per-point colours), else the marker's. Lines are
    // gathered by colour (in steps of 1/16) and width, and stroked once per group.
    const lineWidth = Math.min(width, 3);
    const segment = (a, b) => {
      const c = m.colors && m.colors.length > a ? m.colors[a] : m.color;
      if (!(c.a > 0)) return;
      const q = (v) => Math.round(v * 16) / 16;
      const key = `${rgba({ r: q(c.r), g: q(c.g), b: q(c.b), a: q(c.a) })}|${lineWidth}`;
      let group = this.lines.get(key);
      if (!group) {
        group = [];
        this.lines.set(key, group);
      }
      group.push(this.view.toCanvas(...place(m.points[a])), this.view.toCanvas(...place(m.points[b])));
      this.drawn.markerLines++;
    };
    switch (m.type) {
      case 4: // LINE_STRIP
        for (let k = 0; k + 1 < m.points.length; k++) segment(k, k + 1);
        break;
      case 5: // LINE_LIST
        for (let k = 0; k + 1 < m.points.length; k += 2) segment(k, k + 1);
        break;
      case 6: // CUBE_LIST
      case 7: // SPHERE_LIST
      case 8: // POINTS
        m.points.forEach((p, k) => {
          const [px, py] = this.view.toCanvas(...place(p));
          ctx.fillStyle = m.colors && m.colors[k] ? rgba(m.colors[k]) : color;
          const r = Math.max(1.5, ((m.scale.x || 0.05) * this.view.scale) / 2);
          ctx.fillRect(px - r, py - r, 2 * r, 2 * r);
        });
        break;
      case 1: // CUBE
      case 2: // SPHERE
      case 3: {
        // CYLINDER
        const [px, py] = this.view.toCanvas(pose.x, pose.y);
        ctx.fillStyle = color;
        ctx.beginPath();
        ctx.ellipse(px, py, Math.max(2, (m.scale.x * this.view.scale) / 2),
          Math.max(2, (m.scale.y * this.view.scale) / 2), -pose.yaw, 0, 2 * Math.PI);
        ctx.fill();
        break;
      }
      default:
        break;
    }
  }

  draw(scene, pendingGoal) {
    const { ctx } = this;
    const { canvas } = this.view;
    this.view.fit(scene);
    ctx.clearRect(0, 0, canvas.width, canvas.height);
    this.drawn.markerLines = 0;
    if (scene.map) this.drawn.map = this.grid(scene, scene.map, mapColor);
    if (scene.costmap) this.grid(scene, scene.costmap, costColor);
    this.polyline(scene.plan, "#2e7d32", 2);
    this.lines = new Map();
    for (const markers of scene.markers.values()) for (const m of markers.values()) this.marker(scene, m);
    for (const [key, points] of this.lines) {
      const [style, lineWidth] = key.split("|");
      ctx.strokeStyle = style;
      ctx.lineWidth = Number(lineWidth);
      ctx.beginPath();
      for (let k = 0; k + 1 < points.length; k += 2) {
        ctx.moveTo(points[k][0], points[k][1]);
        ctx.lineTo(points[k + 1][0], points[k + 1][1]);
      }
      ctx.stroke();
    }
    ctx.fillStyle = "#e53935";
    for (const [x, y] of scene.scanPoints) {
      const [px, py] = this.view.toCanvas(x, y);
      ctx.fillRect(px - 1.5, py - 1.5, 3, 3);
    }
    this.drawn.scanPoints = scene.scanPoints.length;
    this.polyline(scene.trail, "rgba(21, 101, 192, 0.6)", 2);
    if (scene.robot) {
      const r = scene.robot;
      const corners = scene.footprint.map(([x, y]) => {
        const p = compose(r, { x, y, yaw: 0 });
        return this.view.toCanvas(p.x, p.y);
      });
      ctx.fillStyle = "rgba(21, 101, 192, 0.85)";
      ctx.beginPath();
      corners.forEach(([px, py], k) => (k === 0 ? ctx.moveTo(px, py) : ctx.lineTo(px, py)));
      ctx.closePath();
      ctx.fill();
      const [cx, cy] = this.view.toCanvas(r.x, r.y);
      const [hx, hy] = this.view.toCanvas(r.x + 0.35 * Math.cos(r.yaw), r.y + 0.35 * Math.sin(r.yaw));
      ctx.strokeStyle = "#fff";
      ctx.lineWidth = 2;
      ctx.beginPath();
      ctx.moveTo(cx, cy);
      ctx.lineTo(hx, hy);
      ctx.stroke();
      this.drawn.robot = true;
      this.drawn.robotPixel = [cx, cy];
    }
    const goal = pendingGoal || scene.goal;
    if (goal) {
      const [gx, gy] = this.view.toCanvas(goal.x, goal.y);
      ctx.strokeStyle = "#ff9800";
      ctx.lineWidth = 3;
      ctx.beginPath();
      ctx.arc(gx, gy, 8, 0, 2 * Math.PI);
      ctx.stroke();
      if (goal.yaw !== undefined) {
        ctx.beginPath();
        ctx.moveTo(gx, gy);
        ctx.lineTo(gx + 20 * Math.cos(goal.yaw), gy - 20 * Math.sin(goal.yaw));
        ctx.stroke();
      }
    }
  }
}

// A time series on a small canvas, with its range written at the left.
export function plot(canvas, series, color) {
  const ctx = canvas.getContext("2d");
  const { width, height } = canvas;
  ctx.clearRect(0, 0, width, height);
  if (series.length < 2) return;
  const t0 = series[0][0];
  const t1 = Math.max(series[series.length - 1][0], t0 + 1);
  let lo = Math.min(...series.map((p) => p[1]));
  let hi = Math.max(...series.map((p) => p[1]));
  if (hi - lo < 1e-3) {
    hi += 0.5;
    lo -= 0.5;
  }
  const x = (t) => 40 + ((t - t0) / (t1 - t0)) * (width - 50);
  const y = (v) => height - 20 - ((v - lo) / (hi - lo)) * (height - 30);
  ctx.strokeStyle = "#bbb";
  ctx.strokeRect(40, 10, width - 50, height - 30);
  ctx.fillStyle = "#444";
  ctx.font = "11px sans-serif";
  ctx.fillText(hi.toFixed(2), 2, 14);
  ctx.fillText(lo.toFixed(2), 2, height - 20);
  ctx.fillText(`${(t1 - t0).toFixed(1)} s`, width - 45, height - 5);
  ctx.strokeStyle = color;
  ctx.lineWidth = 1.5;
  ctx.beginPath();
  series.forEach(([t, v], k) => (k === 0 ? ctx.moveTo(x(t), y(v)) : ctx.lineTo(x(t), y(v))));
  ctx.stroke();
}
