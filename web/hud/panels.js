// The page's panels over the stage: each gets a button that folds it to its first line and back
// (the choice is kept in localStorage), and whenever a panel changes size, folds or the window
// resizes, the stage is told which part of the canvas is left for the dancer.
import { freeArea } from './free-area.js';

const STORE = 'groovenet.folded-panels';
// On a phone the about and status panels start folded, so that the dancer keeps the screen.
const NARROW = '(max-width: 640px)';
const FOLDED_ON_PHONES = ['title', 'hud'];

function loadFolded() {
  try {
    const saved = JSON.parse(localStorage.getItem(STORE));
    if (saved && typeof saved === 'object') return saved;
  } catch { /* storage off or unreadable: the defaults */ }
  return Object.fromEntries(FOLDED_ON_PHONES.map((id) => [id, window.matchMedia(NARROW).matches]));
}

// named: [element, name] per panel (the name is what its fold button says); onArea(area) gets
// the free part of `canvas` ({ x, y, width, height }, CSS pixels).
export function setUpPanels(named, canvas, onArea) {
  const panels = named.map(([panel]) => panel);
  const folded = loadFolded();
  const report = () => {
    const box = canvas.getBoundingClientRect();
    // Rounded out to a grid, so that a figure changing in the status panel does not move the camera.
    const snap = 8;
    const rects = panels.filter((p) => p.offsetParent !== null).map((p) => p.getBoundingClientRect()).map((r) => ({
      left: Math.floor((r.left - box.left) / snap) * snap, right: Math.ceil((r.right - box.left) / snap) * snap,
      top: Math.floor((r.top - box.top) / snap) * snap, bottom: Math.ceil((r.bottom - box.top) / snap) * snap,
    }));
    onArea(freeArea(box.width, box.height, rects));
  };
  for (const [panel, name] of named) {
    const button = Object.assign(document.createElement('button'), { type: 'button', className: 'panel-fold' });
    button.setAttribute('aria-controls', panel.id);
    const show = (isFolded) => {
      panel.classList.toggle('folded', isFolded);
      button.setAttribute('aria-expanded', String(!isFolded));
      button.textContent = isFolded ? `+ ${name}` : '−';
      button.setAttribute('aria-label', `${isFolded ? 'Show' : 'Hide'} ${name}`);
    };
    show(Boolean(folded[panel.id]));
    button.addEventListener('click', () => {
      folded[panel.id] = !panel.classList.contains('folded');
      show(folded[panel.id]);
      try { localStorage.setItem(STORE, JSON.stringify(folded)); } catch { /* not kept, still folded */ }
      report();
    });
    panel.prepend(button);
  }
  const observer = new ResizeObserver(report);
  panels.forEach((p) => observer.observe(p));
  observer.observe(canvas);
  report();
}
