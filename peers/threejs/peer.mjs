// three.js behind wtcheck's process protocol (docs/tracer_protocol.md), as a web developer
// would write the query: in scene mode a THREE.Mesh of a BufferGeometry (float positions,
// uint32 index) with three-mesh-bvh's bounds tree and accelerated raycast, queried by a
// THREE.Raycaster (firstHitOnly); in pairs mode THREE.Ray.intersectTriangle, two-sided.
//
// The float ray becomes JavaScript numbers (doubles, exactly). The Raycaster wants a unit
// direction: it is normalised in double, near and far are tnear |d| and tfar |d|, and the
// reported distance is divided by |d| to give t, rounded to float. Ray.intersectTriangle
// takes the direction as it is; t is ((p - o) . d) / (d . d) of the point it returns.
import { readSync, writeSync } from 'node:fs';
import * as THREE from 'three';
import { acceleratedRaycast, computeBoundsTree } from 'three-mesh-bvh';

THREE.BufferGeometry.prototype.computeBoundsTree = computeBoundsTree;
THREE.Mesh.prototype.raycast = acceleratedRaycast;

const HELLO = 0x4b435457, END = 0, MESH = 1, RAYS = 2, PAIRS = 3, MISS = 0xffffffff;

function readExact(n) {
  const buf = Buffer.alloc(n);
  let got = 0;
  while (got < n) {
    const r = readSync(0, buf, got, n - got, null);
    if (r === 0) process.exit(0);  // the harness went away
    got += r;
  }
  return buf;
}
function writeAll(buf) {
  let off = 0;
  while (off < buf.length) off += writeSync(1, buf, off);
}
const u32 = () => readExact(4).readUInt32LE(0);

function hello() {
  const name = Buffer.from('threejs');
  const pkg = (p) => JSON.parse(readFileText(new URL(`./node_modules/${p}/package.json`, import.meta.url))).version;
  const library = Buffer.from(`three.js ${pkg('three')} (three-mesh-bvh ${pkg('three-mesh-bvh')})`);
  const head = Buffer.alloc(12);
  head.writeUInt32LE(HELLO, 0);
  head.writeUInt32LE(1, 4);
  head.writeUInt32LE(2, 8);  // computes in double
  const n1 = Buffer.alloc(4), n2 = Buffer.alloc(4);
  n1.writeUInt32LE(name.length, 0);
  n2.writeUInt32LE(library.length, 0);
  writeAll(Buffer.concat([head, n1, name, n2, library]));
}
import { readFileSync } from 'node:fs';
function readFileText(url) { return readFileSync(url, 'utf8'); }

if (u32() !== HELLO || u32() !== 1) process.exit(2);
u32();  // the mode: both are served
hello();

let mesh = null;
const raycaster = new THREE.Raycaster();
raycaster.firstHitOnly = true;
const o = new THREE.Vector3(), d = new THREE.Vector3(), a = new THREE.Vector3(), b = new THREE.Vector3(),
      c = new THREE.Vector3(), p = new THREE.Vector3(), bary = new THREE.Vector3();
const ray = new THREE.Ray();

for (;;) {
  const head = readExact(8);
  const tag = head.readUInt32LE(0), count = head.readUInt32LE(4);
  if (tag === END) process.exit(0);
  if (tag === MESH) {
    const nv = u32();
    const vb = readExact(12 * nv), ib = readExact(12 * count);
    const positions = new Float32Array(vb.buffer, vb.byteOffset, 3 * nv);
    const indices = new Uint32Array(ib.buffer, ib.byteOffset, 3 * count);
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(Float32Array.from(positions), 3));
    geometry.setIndex(new THREE.BufferAttribute(Uint32Array.from(indices), 1));
    // indirect: three-mesh-bvh otherwise reorders the index buffer, and faceIndex with it.
    geometry.computeBoundsTree({ indirect: true });
    mesh = new THREE.Mesh(geometry, new THREE.MeshBasicMaterial({ side: THREE.DoubleSide }));
    const reply = Buffer.alloc(8);
    reply.writeUInt32LE(MESH, 0);
    reply.writeUInt32LE(0, 4);
    writeAll(reply);
    continue;
  }
  const floats = tag === RAYS ? 8 : 17;
  const inb = readExact(4 * floats * count);
  const f = new Float32Array(inb.buffer, inb.byteOffset, floats * count);
  const out = Buffer.alloc(8 + 16 * count);
  out.writeUInt32LE(tag, 0);
  out.writeUInt32LE(count, 4);
  for (let i = 0; i < count; ++i) {
    const k = floats * i, at = 8 + 16 * i;
    o.set(f[k], f[k + 1], f[k + 2]);
    d.set(f[k + 3], f[k + 4], f[k + 5]);
    const tnear = f[k + 6], tfar = f[k + 7];
    let hit = false, index = 0, t = 0, u = 0, v = 0;
    if (tag === RAYS) {
      const len = d.length();
      raycaster.set(o, d.clone().divideScalar(len));
      raycaster.near = tnear * len;
      raycaster.far = tfar * len;
      const hits = raycaster.intersectObject(mesh);
      if (hits.length > 0) {
        hit = true;
        index = hits[0].faceIndex;
        t = hits[0].distance / len;
        u = hits[0].barycoord ? hits[0].barycoord.y : 0;
        v = hits[0].barycoord ? hits[0].barycoord.z : 0;
      }
    } else {
      a.set(f[k + 8], f[k + 9], f[k + 10]);
      b.set(f[k + 11], f[k + 12], f[k + 13]);
      c.set(f[k + 14], f[k + 15], f[k + 16]);
      ray.set(o, d);
      if (ray.intersectTriangle(a, b, c, false, p) !== null) {
        t = p.clone().sub(o).dot(d) / d.dot(d);
        hit = t > tnear && t < tfar;
        THREE.Triangle.getBarycoord(p, a, b, c, bary);
        u = bary.y;
        v = bary.z;
        index = 1;
      }
    }
    out.writeUInt32LE(tag === RAYS ? (hit ? index : MISS) : (hit ? 1 : 0), at);
    out.writeFloatLE(hit ? Math.fround(t) : 0, at + 4);
    out.writeFloatLE(hit ? Math.fround(u) : 0, at + 8);
    out.writeFloatLE(hit ? Math.fround(v) : 0, at + 12);
  }
  writeAll(out);
}
