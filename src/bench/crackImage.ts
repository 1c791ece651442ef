// What the crack view's worker sends the page (src/bench/cracks.ts makes it,
// src/panels/crackPanel.ts draws it): a module of its own, so the page's main
// bundle shares the pixel codes without loading the caster.

/** Pixel codes: 0 background, 1 + face index for a hit (by the method), CRACK, FALSE_HIT. */
export const CRACK = 255;
export const FALSE_HIT = 254;

export interface CrackImage {
  size: number;
  pixels: Uint8Array;
  cracks: number;
  falseHits: number;
  /** pixels the reference hits */
  referenceHits: number;
  /** the window's half-width in scene units */
  halfWidth: number;
  /** the aim point, for the caption */
  aimPoint: number[];
}
