// Live charts (uPlot) over a scrolling window of the last 30 s: speed (the report's 5-frame value and the walking
// speed along the tracked path) and acceleration (report figure 4.14),
// cyclic motion (figure 4.13) and the centre of mass x, y, z in the camera frame (figures 4.2-4.4). Every frame
// adds a sample; the plots redraw a few times a second, from the animation loop, so charts never hold up the
// 3D view. The x axis counts seconds back from the newest sample.
import uPlot from 'uplot';

export const kWindowS = 30;
const kRedrawMs = 200;
const kAxisColour = '#9aa4b1';
const kGridColour = 'rgba(154, 164, 177, 0.18)';
const kFont = '12px system-ui, sans-serif';

function yAxis(scale, label, side = 3) {
  return {
    scale, label, side, stroke: kAxisColour, font: kFont, labelFont: kFont, size: 44, labelSize: 16, gap: 3,
    grid: { stroke: kGridColour, width: 1, show: side === 3 }, ticks: { show: false },
  };
}

class LiveChart {
  // series: [{label, stroke, scale, width?}]; axes: y axes from yAxis().
  constructor(container, series, axes) {
    this.container = container;
    this.data = [[], ...series.map(() => [])];
    this.latest = 0;
    const width = Math.max(50, container.clientWidth);
    const height = Math.max(50, container.clientHeight);
    const xAxis = {
      stroke: kAxisColour, font: kFont, labelFont: kFont, label: 'time (s)', labelSize: 14, size: 22, gap: 2,
      grid: { stroke: kGridColour, width: 1 }, ticks: { show: false },
      // Fixed splits every 5 s back from the newest sample: the data scrolls under them, like a scope.
      splits: () => Array.from({ length: kWindowS / 5 + 1 }, (_, i) => this.latest - kWindowS + i * 5),
      values: (u, splits) => splits.map((v) => `${Math.round(v - this.latest)}`),
    };
    this.plot = new uPlot({
      width, height,
      legend: { show: false },
      cursor: { show: false },
      scales: { x: { time: false, range: () => [this.latest - kWindowS, this.latest] } },
      axes: [xAxis, ...axes],
      series: [{}, ...series.map((s) => ({ width: 1.5, ...s, points: { show: false }, spanGaps: false }))],
    }, this.data, container);
    this.resizeObserver = new ResizeObserver(() => {
      this.plot.setSize({ width: Math.max(50, container.clientWidth), height: Math.max(50, container.clientHeight) });
    });
    this.resizeObserver.observe(container);
    this.changed = false;
  }

  // t: seconds (wall clock); values: one number or null per series.
  push(t, values) {
    if (t < this.latest) this.clear();  // the clock went back: start over rather than draw backwards
    this.latest = t;
    this.data[0].push(t);
    values.forEach((v, i) => this.data[i + 1].push(v ?? null));
    let drop = 0;
    while (drop < this.data[0].length && this.data[0][drop] < t - kWindowS - 1) drop += 1;
    if (drop) for (const column of this.data) column.splice(0, drop);
    this.changed = true;
  }

  clear() {
    for (const column of this.data) column.length = 0;
    this.changed = true;
  }

  redraw() {
    if (!this.changed) return;
    this.changed = false;
    this.plot.setData(this.data);
  }

  get points() {
    return this.data[0].length;
  }
}

export class Charts {
  constructor({ motion, cyclic, com }) {
    this.motion = new LiveChart(motion, [
      { label: 'speed', stroke: '#4fa3ff', scale: 'mps' },
      { label: 'walking speed', stroke: '#ffffff', width: 2, scale: 'mps' },
      { label: 'acceleration', stroke: '#ff8a3d', scale: 'mps2' },
    ], [yAxis('mps', 'speed (m/s)'), yAxis('mps2', 'accel. (m/s²)', 1)]);
    this.cyclic = new LiveChart(cyclic, [{ label: 'cyclic motion', stroke: '#5fd38d', scale: 'px' }],
                                [yAxis('px', 'area (px)')]);
    this.com = new LiveChart(com, [
      { label: 'x', stroke: '#ff6b6b', scale: 'm' },
      { label: 'y', stroke: '#5fd38d', scale: 'm' },
      { label: 'z', stroke: '#4fa3ff', scale: 'm' },
    ], [yAxis('m', 'position (m)')]);
    this.lastRedraw = 0;
  }

  // One sample per frame, from its first person (gaps when nobody is seen).
  add(frame) {
    const t = frame.captured_unix_ms / 1000;
    const metrics = frame.people[0]?.metrics;
    const com = metrics?.com;
    this.motion.push(t, [metrics?.speed_mps, metrics?.speed_filtered_mps, metrics?.accel_mps2]);
    this.cyclic.push(t, [metrics?.cyclic_area_px]);
    this.com.push(t, [com?.x, com?.y, com?.z]);
  }

  // Called every animation frame; redraws at most every kRedrawMs.
  tick(nowMs) {
    if (nowMs - this.lastRedraw < kRedrawMs) return;
    this.lastRedraw = nowMs;
    this.motion.redraw();
    this.cyclic.redraw();
    this.com.redraw();
  }

  points() {
    return { motion: this.motion.points, cyclic: this.cyclic.points, com: this.com.points };
  }
}
