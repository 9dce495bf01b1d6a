// A song the visitor gave (a File or a Blob) in an <audio> element: the browser streams it from
// an object URL, demuxing and decoding a little ahead of what plays, so a song of any length
// starts at once and never sits in memory whole. open() resolves with the duration once the
// metadata is read; close() lets go of the element and its URL.
export class SongElement {
  static async open(blob, name) {
    const song = new SongElement(blob, name);
    try {
      await song.metadata;
    } catch (error) {
      song.close();
      throw error;
    }
    return song;
  }

  constructor(blob, name) {
    this.name = name;
    this.url = URL.createObjectURL(blob);
    this.element = new Audio();
    this.element.preload = 'auto';
    this.metadata = new Promise((resolve, reject) => {
      this.element.addEventListener('loadedmetadata', resolve, { once: true });
      this.element.addEventListener('error', () => reject(new Error(`${name}: this browser cannot play it as audio (${this.errorText()})`)), { once: true });
    });
    this.element.src = this.url;
  }

  // Seconds; Infinity where the file does not say (a live recording, some streams).
  get duration() { return this.element?.duration ?? NaN; }
  get currentTime() { return this.element?.currentTime ?? 0; }

  errorText() {
    const error = this.element.error;
    if (!error) return 'unknown error';
    const kinds = { 1: 'reading aborted', 2: 'read error', 3: 'damaged or unsupported data', 4: 'not a format it can play' };
    return kinds[error.code] ?? `media error ${error.code}`;
  }

  close() {
    if (!this.element) return;
    this.element.pause();
    this.element.onended = this.element.onerror = null;
    this.element.removeAttribute('src');
    this.element.load();  // drops the media pipeline and its buffers now, not at garbage collection
    URL.revokeObjectURL(this.url);
    this.element = null;
  }
}
