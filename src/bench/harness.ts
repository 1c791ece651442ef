// Speed harness shared by the CLI (and, later, the page's worker): time
// contestants over the same data, interleaved round by round after a warm-up,
// and report medians. Never a pass/fail: these machines are shared and noisy,
// so speed is a ratio against a peer run in the same process.

export interface Contestant {
  name: string;
  /** Runs one pass over all n tests and returns the hit count. */
  run: () => number;
}

export interface Timing {
  name: string;
  medianMs: number;
  minMs: number;
  mTestsPerS: number;
  hits: number;
}

const now = () => performance.now();

export function median(xs: number[]): number {
  const s = [...xs].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2;
}

/**
 * Times each contestant `rounds` times; each round runs every contestant once,
 * in an order rotated by the round, so drift in the machine's speed falls on
 * all of them alike.
 */
export function timeInterleaved(contestants: Contestant[], n: number, rounds = 21, warmup = 20): Timing[] {
  const times = contestants.map(() => [] as number[]);
  const hits = contestants.map(() => 0);
  for (let w = 0; w < warmup; w++) for (const c of contestants) c.run();
  for (let r = 0; r < rounds; r++) {
    for (let j = 0; j < contestants.length; j++) {
      const k = (j + r) % contestants.length;
      const t0 = now();
      hits[k] = contestants[k].run();
      times[k].push(now() - t0);
    }
  }
  return contestants.map((c, k) => {
    const med = median(times[k]);
    return { name: c.name, medianMs: med, minMs: Math.min(...times[k]), mTestsPerS: n / med / 1e3, hits: hits[k] };
  });
}

export interface PairTiming extends Timing {
  /** The peer's speed measured in this contestant's own pair. */
  peerMTestsPerS: number;
  /** peer time / contestant time, from the same interleaved pair. */
  ratio: number;
}

/**
 * Times each contestant against the peer in a pair of its own, interleaved.
 * The peer's speed depends on what else runs between its passes (its objects
 * are scattered over the heap; measured: three.js's sphere test drops from 49
 * to 34 M tests/s when four kernels share the rounds), so each ratio comes from
 * a pair that differs only in the contestant.
 */
export function timePairs(
  peer: Contestant,
  contestants: Contestant[],
  n: number,
  rounds = 21,
  warmup = 20,
): PairTiming[] {
  return contestants.map((c) => {
    const [p, t] = timeInterleaved([peer, c], n, rounds, warmup);
    return { ...t, peerMTestsPerS: p.mTestsPerS, ratio: p.medianMs / t.medianMs };
  });
}
