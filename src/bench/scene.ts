// The benchmark's ordinary scene: seeded, reproducible, packed exactly as the
// kernels read it. Rays are unit length (three.js's sphere test assumes it)
// and aimed near their primitive, so about half of them hit.

/** mulberry32: a small seeded PRNG (public domain, Tommy Ettinger). */
export function prng(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

export interface BenchScene {
  n: number;
  sphereRays: Float64Array;
  spheres: Float64Array;
  triangleRays: Float64Array;
  triangles: Float64Array;
}

function unitToward(
  out: Float64Array,
  i: number,
  ox: number,
  oy: number,
  oz: number,
  tx: number,
  ty: number,
  tz: number,
) {
  const dx = tx - ox,
    dy = ty - oy,
    dz = tz - oz;
  const len = Math.hypot(dx, dy, dz);
  out.set([ox, oy, oz, dx / len, dy / len, dz / len], 6 * i);
}

export function makeScene(n = 65536, seed = 2026): BenchScene {
  const rnd = prng(seed);
  const u = (a: number, b: number) => a + (b - a) * rnd();
  const sphereRays = new Float64Array(6 * n);
  const spheres = new Float64Array(4 * n);
  const triangleRays = new Float64Array(6 * n);
  const triangles = new Float64Array(9 * n);
  for (let i = 0; i < n; i++) {
    const cx = u(-10, 10),
      cy = u(-10, 10),
      cz = u(-10, 10),
      R = u(0.5, 3);
    spheres.set([cx, cy, cz, R], 4 * i);
    unitToward(
      sphereRays,
      i,
      u(-20, 20),
      u(-20, 20),
      u(-20, 20),
      cx + u(-1.5, 1.5) * R,
      cy + u(-1.5, 1.5) * R,
      cz + u(-1.5, 1.5) * R,
    );
    const ax = u(-5, 5),
      ay = u(-5, 5),
      az = u(-5, 5);
    const bx = ax + u(-3, 3),
      by = ay + u(-3, 3),
      bz = az + u(-3, 3);
    const qx = ax + u(-3, 3),
      qy = ay + u(-3, 3),
      qz = az + u(-3, 3);
    triangles.set([ax, ay, az, bx, by, bz, qx, qy, qz], 9 * i);
    const beta = u(-0.3, 1),
      gamma = u(-0.3, 1);
    unitToward(
      triangleRays,
      i,
      u(-20, 20),
      u(-20, 20),
      u(-20, 20),
      ax + beta * (bx - ax) + gamma * (qx - ax),
      ay + beta * (by - ay) + gamma * (qy - ay),
      az + beta * (bz - az) + gamma * (qz - az),
    );
  }
  return { n, sphereRays, spheres, triangleRays, triangles };
}
