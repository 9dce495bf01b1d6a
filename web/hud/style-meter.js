// The dance styles the model hears in the music, live and small: one <meter> per style, and a
// word while it is still listening. Shown only for a model that hears styles.
export class StyleMeter {
  constructor(element) {
    this.element = element;
    this.meters = [];
    this.verdict = null;
  }

  // The style names of the dancing model (empty: the meter hides).
  setStyles(names) {
    this.element.replaceChildren();
    this.meters = [];
    this.element.hidden = names.length === 0;
    if (names.length === 0) return;
    this.verdict = Object.assign(document.createElement('span'), { className: 'style-verdict', textContent: 'Hears: listening…' });
    this.element.append(this.verdict);
    for (const name of names) {
      const label = Object.assign(document.createElement('label'), { className: 'style-meter' });
      const meter = Object.assign(document.createElement('meter'), { min: 0, max: 1, value: 0.25 });
      label.append(meter, ` ${name}`);
      this.element.append(label);
      this.meters.push({ name, meter });
    }
  }

  // Four probabilities and how much they count yet (0 in silence or at a song's start, 1 once
  // settled): the verdict names the likeliest style only once it counts.
  show(probabilities, evidence) {
    if (this.meters.length === 0 || probabilities.length !== this.meters.length) return;
    let best = 0;
    this.meters.forEach(({ meter }, k) => {
      meter.value = probabilities[k];
      if (probabilities[k] > probabilities[best]) best = k;
    });
    this.verdict.textContent = evidence < 0.5 ? 'Hears: listening…' : `Hears: ${this.meters[best].name}`;
  }
}
