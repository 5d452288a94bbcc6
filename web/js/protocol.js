// What the page reads from the server's WebSocket messages (proto/ws/*.schema.json) and the one coordinate
// change of the viewer. Metres in messages are in the rectified left camera frame (x right, y down, z forward);
// the 3D view uses a y-up world with the left camera at the origin looking along -z, which is a half turn
// about x: (x, y, z) -> (x, -y, -z). A three.js camera with no rotation at the origin then sees what the stereo
// camera sees, and with a level camera the floor is horizontal.
export const kChannels = ['left', 'overlay', 'disparity', 'mask'];

// The 16 key points of hello.keypoints, used until the hello message arrives.
export const kKeypoints = ['head', 'neck', 'waist', 'hip_left', 'hip_right', 'knee_left', 'knee_right',
  'foot_left', 'foot_right', 'shoulder_left', 'shoulder_right', 'hand_left', 'hand_right', 'axis_top',
  'axis_bottom', 'lower_end'];

export const kDirections = {
  stationary: 'stationary',
  front_to_back: 'front to back',
  back_to_front: 'back to front',
  left_to_right: 'left to right',
  right_to_left: 'right to left',
};

export function worldFromCamera(x, y, z, out = [0, 0, 0]) {
  out[0] = x;
  out[1] = -y;
  out[2] = -z;
  return out;
}

// The person's own side of a key point, for colours.
export function sideOf(name) {
  if (name.endsWith('_left')) return 'left';
  if (name.endsWith('_right')) return 'right';
  return 'centre';
}

// A text message as an object with a type, or null when it is not one (the page ignores those).
export function parseMessage(text) {
  try {
    const message = JSON.parse(text);
    return message && typeof message.type === 'string' ? message : null;
  } catch {
    return null;
  }
}

export const has3d = (point) => point != null && point.x != null && point.y != null && point.z != null;

// Wall-clock milliseconds with sub-millisecond resolution, comparable with frame.captured_unix_ms on the
// same machine (both are the system clock).
export const nowUnixMs = () => performance.timeOrigin + performance.now();
