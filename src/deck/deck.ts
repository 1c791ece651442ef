// An example lecture deck (reveal.js, from npm) embedding three states of the
// page. Each figure is an iframe in embed mode; the deck tells each one how
// much it is scaled, so its canvas is drawn at on-screen resolution.
import Reveal from 'reveal.js';
import 'reveal.js/reveal.css';
import 'reveal.js/theme/white.css';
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

function frames(): HTMLIFrameElement[] {
  return Array.from(document.querySelectorAll<HTMLIFrameElement>('.reveal iframe'));
}

function tellScale(): void {
  const scale = deck.getScale?.() ?? 1;
  for (const f of frames()) f.contentWindow?.postMessage({ raylab: 'scale', scale }, '*');
}

// Load every figure up front (data-figure → src; not reveal's lazy data-src,
// which unloads frames), so each is ready when its slide comes up.
for (const f of frames()) {
  const src = f.getAttribute('data-figure');
  if (src) f.src = src;
  f.addEventListener('load', tellScale);
}

deck.initialize().then(() => {
  deck.on('resize', tellScale);
  tellScale();
});

declare global {
  interface Window {
    deck: unknown;
  }
}
window.deck = deck;
