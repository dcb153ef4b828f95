// Pure pose arithmetic the page shares with the Python side (tests/test_studio_js.py runs these under Node and
// compares them with rsmt.motion.turn.turned).

// A pose (J, 3 flat) turned by turnDeg degrees about the vertical axis through its root and moved by (dx, dz) on
// the ground: the target the server builds from the same request (rsmt.motion.turn.turned with the root as pivot).
export function turnedPose(p, J, turnDeg, dx, dz) {
  const out = new Float32Array(J * 3), a = (turnDeg * Math.PI) / 180, cs = Math.cos(a), sn = Math.sin(a);
  const rx = p[0], rz = p[2];
  for (let j = 0; j < J; j++) {
    const x = p[j * 3] - rx, z = p[j * 3 + 2] - rz;
    out[j * 3] = x * cs + z * sn + rx + dx;
    out[j * 3 + 1] = p[j * 3 + 1];
    out[j * 3 + 2] = -x * sn + z * cs + rz + dz;
  }
  return out;
}
