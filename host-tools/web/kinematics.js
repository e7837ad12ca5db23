// Forward kinematics of a suitkf pose: the suit link sends each segment's world orientation
// (q_world_segment, w x y z) and the root position, so a joint sits at its parent's position
// plus the bone offset (in the parent's frame) rotated by the parent's world orientation.

// v rotated by the unit quaternion q = [w, x, y, z]: v + 2 r x (r x v + w v), r = (x, y, z).
export function rotate(q, v) {
  const [w, x, y, z] = q;
  const tx = y * v[2] - z * v[1] + w * v[0];
  const ty = z * v[0] - x * v[2] + w * v[1];
  const tz = x * v[1] - y * v[0] + w * v[2];
  return [v[0] + 2 * (y * tz - z * ty), v[1] + 2 * (z * tx - x * tz), v[2] + 2 * (x * ty - y * tx)];
}

export function worldQuat(frame, joint) {
  const k = 4 * joint;
  return [frame.q[k], frame.q[k + 1], frame.q[k + 2], frame.q[k + 3]];
}

// Joint positions (metres) of one frame; joints are in topological order (parents first).
export function jointPositions(joints, frame) {
  const out = [];
  for (let i = 0; i < joints.length; ++i) {
    const p = joints[i].parent;
    if (p < 0) {
      out.push([frame.root[0], frame.root[1], frame.root[2]]);
      continue;
    }
    const d = rotate(worldQuat(frame, p), joints[i].offset_m);
    out.push([out[p][0] + d[0], out[p][1] + d[1], out[p][2] + d[2]]);
  }
  return out;
}

// The far end of each leaf segment, for drawing its bone: half its own offset continued in its
// own frame (as suitkf export's end sites), or 5 cm along its Y axis for a very short one.
export function leafTips(joints, frame, positions) {
  const hasChild = new Array(joints.length).fill(false);
  for (const j of joints) if (j.parent >= 0) hasChild[j.parent] = true;
  const tips = [];
  for (let i = 0; i < joints.length; ++i) {
    if (hasChild[i]) continue;
    let tip = joints[i].offset_m.map((c) => c * 0.5);
    if (Math.hypot(...tip) < 0.01) tip = [0, 0.05, 0];
    const d = rotate(worldQuat(frame, i), tip);
    tips.push({ joint: i, at: [positions[i][0] + d[0], positions[i][1] + d[1], positions[i][2] + d[2]] });
  }
  return tips;
}
