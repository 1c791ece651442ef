// Build plugins shared by the page, single-file and deck builds.
import type { Plugin } from 'vite';

/**
 * KaTeX's CSS offers each font as woff2, woff and ttf; every browser raylab
 * supports reads woff2, so the other two are dropped (a third of the size,
 * and what lets the single-file build inline its fonts under 1.5 MB).
 */
export function katexWoff2Only(): Plugin {
  return {
    name: 'raylab-katex-woff2-only',
    enforce: 'pre',
    transform(code, id) {
      if (!/katex(\.min)?\.css/.test(id)) return null;
      return code.replace(/,url\([^)]*?\.woff\) format\("woff"\)|,url\([^)]*?\.ttf\) format\("truetype"\)/g, '');
    },
  };
}
