// node export.js DATA.json OUT.mcap: writes a run (the "swarmsim.view/1" JSON that `swarm export`
// reads from a results directory, docs/VIEW.md) as MCAP with the official writer (@mcap/core) and
// Foxglove's published JSON schemas (@foxglove/schemas), JSON-encoded messages. Channels:
//   /scene                    foxglove.SceneUpdate    every tick: a sphere of diameter 2r per drone
//   /drone/ID/pose            foxglove.PoseInFrame    every tick, per drone: position and attitude
//   /drone/ID/p_e             foxglove.Point3InFrame  every tick, per flying drone: p_e in F (3.81a)
//   /events                   foxglove.Log            the run's verdict (t = 0), one per collision and sanity event,
//                                                     one per drone whose position stopped being finite
// A position that was not finite (null in DATA) is never written as a number: that drone has no sphere
// and no pose at those ticks.
// Frames: Foxglove's 3D panel is z up, so W (NED) is written as world = ENU (x east, y north,
// z up) and the body FRD as FLU. Log times are sim time since t = 0.
"use strict";
const fs = require("fs");
const { McapWriter } = require("@mcap/core");
const schemas = require("@foxglove/schemas/jsonschema");

class FileWritable {
  constructor(fd) { this.fd = fd; this.pos = 0n; }
  position() { return this.pos; }
  async write(buffer) {
    let off = 0;
    while (off < buffer.length) off += fs.writeSync(this.fd, buffer, off, buffer.length - off);
    this.pos += BigInt(buffer.length);
  }
}

const ns = (t) => BigInt(Math.round(t * 1e9));
const stamp = (t) => { const n = ns(t); return { sec: Number(n / 1000000000n), nsec: Number(n % 1000000000n) }; };
const enu = (x, y, z) => ({ x: y, y: x, z: -z });  // W (NED) -> world (ENU)
const finite = (d, k) => Number.isFinite(d.x[k]) && Number.isFinite(d.y[k]) && Number.isFinite(d.z[k]) &&
                         (!d.q || d.q[k].every(Number.isFinite));

// q (w, x, y, z) of B (FRD) -> W (NED) as the rotation FLU -> ENU: R' = P R Q, P = [[0,1,0],[1,0,0],[0,0,-1]], Q = diag(1,-1,-1).
function attitudeEnu(q) {
  if (!q) return { x: 0, y: 0, z: 0, w: 1 };
  const [w, x, y, z] = q;
  const R = [[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
             [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
             [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]];
  const PR = [R[1], R[0], R[2].map((v) => -v)];
  const M = PR.map((row) => [row[0], -row[1], -row[2]]);
  const tr = M[0][0] + M[1][1] + M[2][2];
  let qw, qx, qy, qz;
  if (tr > 0) {
    const s = 2 * Math.sqrt(tr + 1);
    qw = s / 4; qx = (M[2][1] - M[1][2]) / s; qy = (M[0][2] - M[2][0]) / s; qz = (M[1][0] - M[0][1]) / s;
  } else if (M[0][0] > M[1][1] && M[0][0] > M[2][2]) {
    const s = 2 * Math.sqrt(1 + M[0][0] - M[1][1] - M[2][2]);
    qw = (M[2][1] - M[1][2]) / s; qx = s / 4; qy = (M[0][1] + M[1][0]) / s; qz = (M[0][2] + M[2][0]) / s;
  } else if (M[1][1] > M[2][2]) {
    const s = 2 * Math.sqrt(1 + M[1][1] - M[0][0] - M[2][2]);
    qw = (M[0][2] - M[2][0]) / s; qx = (M[0][1] + M[1][0]) / s; qy = s / 4; qz = (M[1][2] + M[2][1]) / s;
  } else {
    const s = 2 * Math.sqrt(1 + M[2][2] - M[0][0] - M[1][1]);
    qw = (M[1][0] - M[0][1]) / s; qx = (M[0][2] + M[2][0]) / s; qy = (M[1][2] + M[2][1]) / s; qz = s / 4;
  }
  return { x: qx, y: qy, z: qz, w: qw };
}

const PALETTE = [[0.12, 0.47, 0.71], [1, 0.5, 0.05], [0.17, 0.63, 0.17], [0.84, 0.15, 0.16], [0.58, 0.4, 0.74],
                 [0.55, 0.34, 0.29], [0.89, 0.47, 0.76], [0.5, 0.5, 0.5], [0.74, 0.74, 0.13], [0.09, 0.75, 0.81]];

async function main() {
  const [dataFile, outFile] = process.argv.slice(2);
  if (!dataFile || !outFile) {
    console.error("usage: node export.js DATA.json OUT.mcap");
    process.exit(3);
  }
  const D = JSON.parse(fs.readFileSync(dataFile, "utf8"));
  const fd = fs.openSync(outFile, "wx");  // exclusive: never an existing file or a link
  const writer = new McapWriter({ writable: new FileWritable(fd), useStatistics: true, useChunks: true, useSummaryOffsets: true });
  await writer.start({ profile: "", library: "swarmsim swarm export (@mcap/core)" });
  const schemaIds = {};
  const schema = async (s) => {
    if (!(s.title in schemaIds))
      schemaIds[s.title] = await writer.registerSchema({ name: s.title, encoding: "jsonschema", data: Buffer.from(JSON.stringify(s)) });
    return schemaIds[s.title];
  };
  const channel = async (topic, s) => writer.registerChannel({ topic, schemaId: await schema(s), messageEncoding: "json", metadata: new Map() });
  const scene = await channel("/scene", schemas.SceneUpdate);
  const pose = [], pe = [];
  for (const d of D.drones) {
    pose.push(await channel(`/drone/${d.id}/pose`, schemas.PoseInFrame));
    pe.push(d.kind === "flying" && d.pe_xyz ? await channel(`/drone/${d.id}/p_e`, schemas.Point3InFrame) : null);
  }
  const events = await channel("/events", schemas.Log);
  const seq = new Map();
  const put = async (ch, t, msg) => {
    const n = seq.get(ch) || 0;
    seq.set(ch, n + 1);
    await writer.addMessage({ channelId: ch, sequence: n, logTime: ns(t), publishTime: ns(t), data: Buffer.from(JSON.stringify(msg)) });
  };
  const r = D.collision_distance / 2;
  for (let k = 0; k < D.t.length; ++k) {
    const t = D.t[k], ts = stamp(t);
    const entities = [];
    D.drones.forEach((d, n) => {
      if (!finite(d, k)) return;
      const [cr, cg, cb] = PALETTE[n % PALETTE.length];
      const p = enu(d.x[k], d.y[k], d.z[k]);
      entities.push({
        timestamp: ts, frame_id: "world", id: `drone-${d.id}`, lifetime: { sec: 0, nsec: 0 }, frame_locked: false,
        metadata: [{ key: "kind", value: d.kind }],
        arrows: [], cubes: [], cylinders: [], lines: [], triangles: [], models: [],
        spheres: [{ pose: { position: p, orientation: attitudeEnu(d.q && d.q[k]) }, size: { x: 2 * r, y: 2 * r, z: 2 * r },
                    color: { r: cr, g: cg, b: cb, a: d.kind === "virtual" ? 0.4 : 1 } }],
        texts: [{ pose: { position: { x: p.x, y: p.y, z: p.z + 2 * r }, orientation: { x: 0, y: 0, z: 0, w: 1 } },
                  billboard: true, font_size: 14, scale_invariant: true, color: { r: 0, g: 0, b: 0, a: 1 }, text: String(d.id) }],
      });
    });
    await put(scene, t, { deletions: [], entities });
    for (let n = 0; n < D.drones.length; ++n) {
      const d = D.drones[n];
      if (finite(d, k))
        await put(pose[n], t, { timestamp: ts, frame_id: "world",
                              pose: { position: enu(d.x[k], d.y[k], d.z[k]), orientation: attitudeEnu(d.q && d.q[k]) } });
      if (pe[n] !== null && d.pe_xyz[k].every(Number.isFinite)) {
        const v = d.pe_xyz[k];
        await put(pe[n], t, { timestamp: ts, frame_id: "F", point: { x: v[0], y: v[1], z: v[2] } });
      }
    }
  }
  const log = (t, level, message) => put(events, t, { timestamp: stamp(t), level, message, name: "swarmsim", file: "", line: 0 });
  const V = D.verdict;
  await log(D.t.length ? D.t[0] : 0, V.status === "ok" ? 2 : 4, `verdict: ${V.status}` + (V.reasons.length ? ": " + V.reasons.join("; ") : ""));
  for (const d of D.drones) {
    const k = d.x.findIndex((_, k) => !finite(d, k));
    if (k >= 0) await log(D.t[k], 4, `drone ${d.id}: position or attitude not finite from t = ${D.t[k]} s`);
  }
  for (const c of D.collisions) await log(c.t, 4, `collision ${c.pair.join("-")}: closest ${c.distance} m at t = ${c.t_min} s`);
  for (const e of D.sanity) await log(e.t, 3, `sanity: ${e.event} drone ${e.id}`);
  await writer.end();
  fs.closeSync(fd);
}

main().catch((e) => {  // a system error (e.code, e.g. EEXIST) in one line; anything else with its stack
  console.error("export.js: " + (e && e.code ? e.message : e && e.stack ? e.stack : e));
  process.exit(1);
});
