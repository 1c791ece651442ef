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

/** The Content-Security-Policy of the served page: everything from its own origin, nothing inline. */
export const CSP_SERVED = [
  "default-src 'self'",
  "script-src 'self'",
  "style-src 'self'",
  "img-src 'self' data: blob:",
  "font-src 'self' data:",
  "connect-src 'self'",
  "worker-src 'self' blob:",
  "object-src 'none'",
  "base-uri 'none'",
  "form-action 'none'",
].join('; ');

/**
 * Adds the CSP as a <meta> tag to the built page (not in dev, where Vite
 * injects styles inline). With `hashes`, for the single-file build, the inline
 * <script> and <style> blocks are allowed by their SHA-256 hashes instead of
 * 'self', computed after the single-file plugin has inlined them.
 */
export function contentSecurityPolicy(options: { hashes?: boolean; pages?: string[] } = {}): Plugin {
  const pages = options.pages ?? ['index.html'];
  let outDir = 'dist';
  return {
    name: 'raylab-csp',
    apply: 'build',
    enforce: 'post',
    configResolved(c) {
      outDir = c.build.outDir;
    },
    transformIndexHtml: {
      order: 'post',
      handler(html, ctx) {
        if (options.hashes || !pages.some((p) => ctx.filename.endsWith(p))) return html;
        return html.replace(
          '<head>',
          `<head>\n    <meta http-equiv="Content-Security-Policy" content="${CSP_SERVED}" />`,
        );
      },
    },
    async closeBundle() {
      if (!options.hashes) return;
      const { readFile, writeFile } = await import('node:fs/promises');
      const { createHash } = await import('node:crypto');
      const { join } = await import('node:path');
      for (const page of pages) {
        const file = join(outDir, page);
        let html: string;
        try {
          html = await readFile(file, 'utf8');
        } catch {
          continue; // this pass did not build that page
        }
        if (html.includes('Content-Security-Policy')) continue;
        const hash = (s: string) => `'sha256-${createHash('sha256').update(s, 'utf8').digest('base64')}'`;
        const scripts = [...html.matchAll(/<script\b[^>]*>([\s\S]*?)<\/script>/g)].map((m) => hash(m[1]));
        const styles = [...html.matchAll(/<style\b[^>]*>([\s\S]*?)<\/style>/g)].map((m) => hash(m[1]));
        const csp = [
          "default-src 'none'",
          `script-src ${scripts.join(' ')}`,
          `style-src ${styles.join(' ')}`,
          'img-src data: blob:',
          'font-src data:',
          'worker-src blob:',
          "object-src 'none'",
          "base-uri 'none'",
          "form-action 'none'",
        ].join('; ');
        html = html.replace('<head>', `<head>\n    <meta http-equiv="Content-Security-Policy" content="${csp}" />`);
        await writeFile(file, html);
      }
    },
  };
}
