// A small live plot of descriptor values in the HUD: one line per series, the last `capacity`
// frames, each series scaled by its own slowly decaying maximum so that loud and quiet songs
// both fill the plot.
export class DescriptorPlot {
  constructor(canvas, series, { capacity = 180 } = {}) {
    this.canvas = canvas;
    this.context = canvas.getContext('2d');
    this.series = series.map((s) => ({ ...s, values: new Float32Array(capacity), max: 1e-6 }));
    this.capacity = capacity;
    this.count = 0;
    this.head = 0;
  }

  // values: one number per series, in the order given to the constructor.
  push(values) {
    this.series.forEach((s, k) => {
      s.values[this.head] = values[k];
      s.max = Math.max(s.max * 0.999, Math.abs(values[k]));
    });
    this.head = (this.head + 1) % this.capacity;
    this.count = Math.min(this.count + 1, this.capacity);
  }

  clear() {
    this.count = 0;
    this.head = 0;
    this.series.forEach((s) => { s.max = 1e-6; });
  }

  draw() {
    const { context: g, canvas } = this;
    const w = canvas.width, h = canvas.height;
    g.clearRect(0, 0, w, h);
    for (const s of this.series) {
      g.strokeStyle = s.color;
      g.lineWidth = 1.5;
      g.beginPath();
      for (let i = 0; i < this.count; ++i) {
        const index = (this.head - this.count + i + this.capacity) % this.capacity;
        const x = (i / (this.capacity - 1)) * w;
        const y = h - 2 - (s.values[index] / s.max) * (h - 4);
        if (i === 0) g.moveTo(x, y); else g.lineTo(x, y);
      }
      g.stroke();
    }
  }
}
