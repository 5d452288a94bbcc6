// The skeletons of the newest frame: per person, a sphere per key point with 3D coordinates and a cylinder per
// bone of the person's model level (frame.people[].bones), coloured by the person's own side (left orange,
// right blue, centre light), plus the person's 3D bounding box (frame boxes.box3d). A sphere's size follows its
// joint's confidence, down to kMinJointScale of its radius at 0, so a coach sees which joints the server trusts
// less (a person partly out of view, a joint far from its track). Meshes are made once and reused: a frame only
// moves, scales and hides them.
import * as THREE from 'three';
import { has3d, kKeypoints, sideOf, worldFromCamera } from './protocol.js';

const kMaxPeople = 4;
const kMaxBones = 24;
const kJointRadiusM = 0.045;
const kMinJointScale = 0.4;
const kBoneRadiusM = 0.02;
const kColours = { left: 0xff8a3d, right: 0x3db2ff, centre: 0xeef1f4 };

const up = new THREE.Vector3(0, 1, 0);

// A joint sphere's scale for a confidence in 0..1 (a missing confidence counts as full).
export function jointScale(confidence) {
  const c = Number.isFinite(confidence) ? Math.min(Math.max(confidence, 0), 1) : 1;
  return kMinJointScale + (1 - kMinJointScale) * c;
}

function boneSide(a, b) {
  const sa = sideOf(a);
  const sb = sideOf(b);
  return sa === sb ? sa : 'centre';
}

class PersonView {
  constructor(group, jointGeometry, boneGeometry, materials, boxMaterial) {
    this.joints = new Map();
    for (const name of kKeypoints) {
      const mesh = new THREE.Mesh(jointGeometry, materials[sideOf(name)]);
      mesh.visible = false;
      mesh.name = name;
      group.add(mesh);
      this.joints.set(name, mesh);
    }
    this.bones = [];
    for (let i = 0; i < kMaxBones; i += 1) {
      const mesh = new THREE.Mesh(boneGeometry, materials.centre);
      mesh.visible = false;
      group.add(mesh);
      this.bones.push(mesh);
    }
    const edges = new THREE.EdgesGeometry(new THREE.BoxGeometry(1, 1, 1));
    this.box = new THREE.LineSegments(edges, boxMaterial);
    this.box.visible = false;
    group.add(this.box);
    this.materials = materials;
    this.id = null;
  }

  hide() {
    for (const mesh of this.joints.values()) mesh.visible = false;
    for (const mesh of this.bones) mesh.visible = false;
    this.box.visible = false;
    this.id = null;
  }

  update(person, showBox) {
    this.id = person.id;
    const world = [0, 0, 0];
    for (const [name, mesh] of this.joints) {
      const point = person.joints[name];
      mesh.visible = has3d(point);
      if (!mesh.visible) continue;
      mesh.position.fromArray(worldFromCamera(point.x, point.y, point.z, world));
      mesh.scale.setScalar(jointScale(point.confidence));
    }
    let used = 0;
    for (const [from, to] of person.bones) {
      const a = this.joints.get(from);
      const b = this.joints.get(to);
      if (!a?.visible || !b?.visible || used >= this.bones.length) continue;
      const bone = this.bones[used];
      used += 1;
      const direction = b.position.clone().sub(a.position);
      const length = direction.length();
      bone.visible = length > 1e-6;
      bone.position.copy(a.position).addScaledVector(direction, 0.5);
      bone.quaternion.setFromUnitVectors(up, direction.normalize());
      bone.scale.set(1, length, 1);
      bone.material = this.materials[boneSide(from, to)];
    }
    for (let i = used; i < this.bones.length; i += 1) this.bones[i].visible = false;
    this.lastBox = person.boxes?.box3d ?? null;
    this.updateBox(this.lastBox, showBox);
  }

  updateBox(box, show) {
    this.box.visible = show && box != null;
    if (!this.box.visible) return;
    // min/max in the camera frame; the half turn about x swaps the order of y and z.
    const [x0, y0, z0] = box.min_m;
    const [x1, y1, z1] = box.max_m;
    this.box.position.set((x0 + x1) / 2, -(y0 + y1) / 2, -(z0 + z1) / 2);
    this.box.scale.set(Math.max(x1 - x0, 1e-3), Math.max(y1 - y0, 1e-3), Math.max(z1 - z0, 1e-3));
  }

  // Key point name -> world position [x, y, z] of the visible spheres (read by the test hook).
  positions() {
    const out = {};
    for (const [name, mesh] of this.joints) if (mesh.visible) out[name] = mesh.position.toArray();
    return out;
  }

  // Key point name -> scale of the visible spheres (read by the test hook).
  scales() {
    const out = {};
    for (const [name, mesh] of this.joints) if (mesh.visible) out[name] = mesh.scale.x;
    return out;
  }
}

export class SkeletonView {
  constructor(stage) {
    this.group = new THREE.Group();
    stage.add(this.group);
    const jointGeometry = new THREE.SphereGeometry(kJointRadiusM, 16, 12);
    const boneGeometry = new THREE.CylinderGeometry(kBoneRadiusM, kBoneRadiusM, 1, 10);
    const materials = Object.fromEntries(Object.entries(kColours)
      .map(([side, colour]) => [side, new THREE.MeshLambertMaterial({ color: colour })]));
    const boxMaterial = new THREE.LineBasicMaterial({ color: 0xffe08a });
    this.people = Array.from({ length: kMaxPeople },
                             () => new PersonView(this.group, jointGeometry, boneGeometry, materials, boxMaterial));
    this.showBox = true;
  }

  update(frame) {
    this.people.forEach((view, i) => {
      const person = frame.people[i];
      if (person) view.update(person, this.showBox);
      else view.hide();
    });
  }

  setShowBox(show) {
    this.showBox = show;
    for (const view of this.people) if (view.id !== null) view.updateBox(view.lastBox, show);
  }

  positions() {
    return this.people.filter((view) => view.id !== null).map((view) => ({ id: view.id, joints: view.positions() }));
  }

  scales() {
    return this.people.filter((view) => view.id !== null).map((view) => ({ id: view.id, joints: view.scales() }));
  }
}
