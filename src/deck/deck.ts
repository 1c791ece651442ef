// An example lecture deck (reveal.js, from npm) embedding states of the
// page. Each figure is an iframe in embed mode, loaded only when its slide is
// near: the current slide's figure first, and the neighbours' once it has
// loaded — so the deck opens with one figure loading, not all of them at once
// (issue 10: three figures loading together blocked the main thread ~4.5 s).
// A figure once loaded stays loaded (reveal's own data-src lazy loading
// unloads frames, which would throw away what the reader dragged). Idle
// figures do no work: the page draws only when its state changes.
//
// The deck tells each figure how much it is scaled, so its canvas is drawn at
// on-screen resolution; a figure that has the keyboard hands it back on Esc
// ({ raylab: 'escape' }), as slide 1 promises.
import Reveal from 'reveal.js';
import 'reveal.js/reveal.css';
// The deck's own light theme (deck.css), not reveal's white.css: that one inlines
// four web fonts (~600 KB of CSS in the single file) that the deck parses before
// its first figure can start loading.
import './deck.css';

const still = window.matchMedia?.('(prefers-reduced-motion: reduce)').matches === true;
const deck = new Reveal({
  hash: true,
  width: 1280,
  height: 720,
  margin: 0.04,
  embedded: false,
  transition: still ? 'none' : 'slide',
  backgroundTransition: still ? 'none' : 'fade',
});

/** How many slides away a figure loads (1: the next and the previous slide's). */
const NEAR = 1;
/**
 * A figure that has not said it has loaded after this long (an error) stops
 * holding up the next one. Only a fallback: a figure says when it has loaded,
 * and the next starts then.
 */
const GIVE_UP_MS = 15_000;

interface Figure {
  frame: HTMLIFrameElement;
  /** Its slide's index (horizontal). */
  slide: number;
  /**
   * loaded: its page and 3D view are built (the next figure may start); ready:
   * its first frame is drawn. A figure on a slide not shown can stay loaded
   * until its slide is: Chromium draws no frame in an off-screen frame of
   * another origin, and every file:// page is one.
   */
  state: 'waiting' | 'loading' | 'loaded' | 'ready';
}

const slides = Array.from(document.querySelectorAll<HTMLElement>('.reveal .slides > section'));
const figures: Figure[] = Array.from(document.querySelectorAll<HTMLIFrameElement>('.reveal iframe')).map((frame) => ({
  frame,
  slide: slides.indexOf(frame.closest<HTMLElement>('.slides > section')!),
  state: 'waiting',
}));

/** When each figure started loading, had loaded and was ready (performance.now(), for the tests and for the curious). */
const times: { slide: number; loading: number; loaded: number; ready: number }[] = figures.map((f) => ({
  slide: f.slide,
  loading: NaN,
  loaded: NaN,
  ready: NaN,
}));

function tellScale(f: Figure): void {
  const scale = deck.getScale?.() ?? 1;
  f.frame.contentWindow?.postMessage({ raylab: 'scale', scale }, '*');
}

function load(f: Figure): void {
  if (f.state !== 'waiting') return;
  const src = f.frame.getAttribute('data-figure');
  if (!src) return;
  f.state = 'loading';
  times[figures.indexOf(f)].loading = performance.now();
  f.frame.addEventListener('load', () => tellScale(f));
  f.frame.src = src;
  setTimeout(() => {
    if (f.state !== 'loading') return;
    f.state = 'loaded';
    loadNear();
  }, GIVE_UP_MS);
}

/**
 * Loads what the current slide needs: the nearest waiting figure within NEAR
 * slides, one at a time — the next starts when the one loading has loaded.
 */
function loadNear(here = deck.getIndices().h): void {
  if (figures.some((f) => f.state === 'loading')) return;
  // The figure on screen draws its first frame before the next starts loading.
  if (figures.some((f) => f.slide === here && f.state === 'loaded')) return;
  const next = figures
    .filter((f) => f.state === 'waiting' && Math.abs(f.slide - here) <= NEAR)
    .sort((a, b) => Math.abs(a.slide - here) - Math.abs(b.slide - here) || a.slide - b.slide)[0];
  if (next) load(next);
}

window.addEventListener('message', (ev) => {
  const m = ev.data as { raylab?: string } | null;
  const f = figures.find((x) => x.frame.contentWindow === ev.source);
  if (!m || !f) return;
  if (m.raylab === 'loaded' && f.state === 'loading') {
    f.state = 'loaded';
    times[figures.indexOf(f)].loaded = performance.now();
    tellScale(f);
    loadNear();
  } else if (m.raylab === 'ready') {
    if (f.state === 'loading') times[figures.indexOf(f)].loaded = performance.now();
    f.state = 'ready';
    times[figures.indexOf(f)].ready = performance.now();
    tellScale(f);
    loadNear();
  } else if (m.raylab === 'escape') {
    // The figure gives the keyboard back: focus leaves the frame, and the arrows drive the deck again.
    f.frame.blur();
    deck.getRevealElement()?.focus?.();
  }
});

// The first figure starts loading now, before reveal.js lays the deck out:
// the slide comes from the URL as reveal.js reads it (#/2 is the third slide).
loadNear(Number(/^#\/(\d+)/.exec(location.hash)?.[1] ?? 0));
deck.initialize().then(() => {
  deck.on('resize', () => figures.forEach(tellScale));
  deck.on('slidechanged', () => loadNear());
  loadNear();
});

declare global {
  interface Window {
    deck: unknown;
    deckFigures: unknown;
  }
}
window.deck = deck;
window.deckFigures = { times, states: () => figures.map((f) => f.state) };
