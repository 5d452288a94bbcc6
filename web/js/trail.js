// The movement trail of the centre of mass, as in the report's figure 3.5: a line through the last seconds of
// positions, fading from black (oldest) to white (newest). One preallocated buffer; a draw rewrites the points
// in order and their colours only when the count changed.
import * as THREE from 'three';

const kCapacity = 60 * 60;  // 60 s at 60 frames per second

export class Trail {
  constructor(stage, lengthS = 10) {
    this.lengthS = lengthS;
    this.times = [];
    this.points = [];  // [x, y, z] world
    this.positions = new Float32Array(kCapacity * 3);
    this.colours = new Float32Array(kCapacity * 3);
    this.geometry = new THREE.BufferGeometry();
    this.geometry.setAttribute('position', new THREE.BufferAttribute(this.positions, 3).setUsage(THREE.DynamicDrawUsage));
    this.geometry.setAttribute('color', new THREE.BufferAttribute(this.colours, 3).setUsage(THREE.DynamicDrawUsage));
    this.geometry.setDrawRange(0, 0);
    this.line = new THREE.Line(this.geometry, new THREE.LineBasicMaterial({ vertexColors: true }));
    this.line.frustumCulled = false;  // the bounding sphere would go stale as the buffer changes
    stage.add(this.line);
    this.colouredCount = -1;
    this.changed = false;
  }

  // timeS: capture time in seconds; point: world [x, y, z].
  push(timeS, point) {
    if (this.times.length && timeS < this.times[this.times.length - 1]) this.clear();  // the source started over
    this.times.push(timeS);
    this.points.push(point);
    this.trim(timeS);
    this.changed = true;
  }

  trim(nowS) {
    let drop = 0;
    while (drop < this.times.length && (this.times[drop] < nowS - this.lengthS || this.times.length - drop > kCapacity)) {
      drop += 1;
    }
    if (drop) {
      this.times.splice(0, drop);
      this.points.splice(0, drop);
    }
  }

  setLength(seconds) {
    this.lengthS = seconds;
    if (this.times.length) this.trim(this.times[this.times.length - 1]);
    this.changed = true;
  }

  clear() {
    this.times.length = 0;
    this.points.length = 0;
    this.changed = true;
  }

  // Copies the points into the buffer; returns whether anything changed (the stage then redraws).
  update() {
    if (!this.changed) return false;
    this.changed = false;
    const count = this.points.length;
    for (let i = 0; i < count; i += 1) this.positions.set(this.points[i], i * 3);
    if (count !== this.colouredCount) {
      for (let i = 0; i < count; i += 1) {
        const shade = count > 1 ? i / (count - 1) : 1;
        this.colours.fill(shade, i * 3, i * 3 + 3);
      }
      this.geometry.attributes.color.needsUpdate = true;
      this.colouredCount = count;
    }
    this.geometry.attributes.position.needsUpdate = true;
    this.geometry.setDrawRange(0, count);
    return true;
  }

  get length() {
    return this.points.length;
  }
}
