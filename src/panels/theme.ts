// The theme button: auto (as the system says), light, dark. It sets
// data-theme on the root element, which the CSS and the plot read, and tells
// its owner (the 3D view has colours of its own). Not part of the state: a
// link carries the scene, not the reader's theme.

import { h, setText } from './dom';

const THEMES = ['auto', 'light', 'dark'] as const;

export class ThemeButton {
  readonly el: HTMLButtonElement;
  private theme: (typeof THEMES)[number] = 'auto';
  private readonly system = window.matchMedia?.('(prefers-color-scheme: dark)');

  constructor(private readonly onChange: (dark: boolean) => void) {
    this.el = h('button', { type: 'button', class: 'theme', title: 'Light, dark, or as the system says' });
    this.el.addEventListener('click', () => {
      this.theme = THEMES[(THEMES.indexOf(this.theme) + 1) % THEMES.length];
      this.apply();
    });
    this.system?.addEventListener?.('change', () => this.apply());
    this.apply();
  }

  get dark(): boolean {
    return this.theme === 'dark' || (this.theme === 'auto' && this.system?.matches === true);
  }

  private apply(): void {
    document.documentElement.dataset.theme = this.dark ? 'dark' : 'light';
    setText(this.el, `Theme: ${this.theme}`);
    this.onChange(this.dark);
  }
}
