// A small reader of WebM (Matroska) files for the recording test: the EBML header's DocType, the
// tracks (number and type) and every block's timestamp, in seconds. It walks the file flat:
// the masters it needs (Segment, Cluster, Tracks, TrackEntry, BlockGroup) are entered, every
// other element is skipped by its size. MediaRecorder writes the Segment and its Clusters with an
// unknown size (it streams), which a flat walk reads as it reads any other.
const IDS = {
  EBML: 0x1a45dfa3, DocType: 0x4282, Segment: 0x18538067, Info: 0x1549a966, TimecodeScale: 0x2ad7b1, Duration: 0x4489,
  Tracks: 0x1654ae6b, TrackEntry: 0xae, TrackNumber: 0xd7, TrackType: 0x83, CodecID: 0x86,
  Cluster: 0x1f43b675, Timecode: 0xe7, SimpleBlock: 0xa3, BlockGroup: 0xa0, Block: 0xa1,
};
const ENTERED = new Set([IDS.EBML, IDS.Segment, IDS.Info, IDS.Tracks, IDS.TrackEntry, IDS.Cluster, IDS.BlockGroup]);
export const TRACK_TYPES = { 1: 'video', 2: 'audio' };

// A variable-length integer at `at`: its value (the marker bit removed unless keepMarker), its
// length, and whether it is the reserved "unknown size".
function vint(bytes, at, keepMarker = false) {
  const first = bytes[at];
  if (first === undefined) throw new Error(`WebM: file ends inside an element header at byte ${at}`);
  let length = 1;
  while (length <= 8 && !(first & (0x80 >> (length - 1)))) ++length;
  if (length > 8) throw new Error(`WebM: invalid variable-length integer at byte ${at}`);
  if (at + length > bytes.length) throw new Error(`WebM: file ends inside an element header at byte ${at}`);
  let value = keepMarker ? first : first & (0xff >> length);
  let allOnes = value === (0xff >> length);
  for (let i = 1; i < length; ++i) {
    value = value * 256 + bytes[at + i];
    allOnes &&= bytes[at + i] === 0xff;
  }
  return { value, length, unknown: !keepMarker && allOnes };
}

const uint = (bytes, at, size) => { let v = 0; for (let i = 0; i < size; ++i) v = v * 256 + bytes[at + i]; return v; };
function float(bytes, at, size) {
  const view = new DataView(bytes.buffer, bytes.byteOffset + at, size);
  return size === 4 ? view.getFloat32(0) : view.getFloat64(0);
}

export function readWebm(bytes) {
  const result = { docType: null, timecodeScale: 1e6, duration: null, tracks: [], blocks: [], sawSegment: false, sawTracks: false, clusters: 0 };
  let clusterTime = 0;
  for (let at = 0; at < bytes.length;) {
    const id = vint(bytes, at, true);
    const size = vint(bytes, at + id.length);
    const body = at + id.length + size.length;
    if (ENTERED.has(id.value)) {
      if (id.value === IDS.Segment) result.sawSegment = true;
      if (id.value === IDS.Tracks) result.sawTracks = true;
      if (id.value === IDS.TrackEntry) result.tracks.push({ number: null, type: null, codec: null });
      if (id.value === IDS.Cluster) result.clusters += 1;
      at = body;
      continue;
    }
    if (size.unknown) throw new Error(`WebM: element 0x${id.value.toString(16)} of unknown size at byte ${at}`);
    const end = body + size.value;
    if (end > bytes.length) throw new Error(`WebM: element 0x${id.value.toString(16)} at byte ${at} runs past the end of the file`);
    const track = result.tracks.at(-1);
    switch (id.value) {
      case IDS.DocType: result.docType = new TextDecoder().decode(bytes.subarray(body, end)); break;
      case IDS.TimecodeScale: result.timecodeScale = uint(bytes, body, size.value); break;
      case IDS.Duration: result.duration = float(bytes, body, size.value); break;
      case IDS.TrackNumber: track.number = uint(bytes, body, size.value); break;
      case IDS.TrackType: track.type = TRACK_TYPES[uint(bytes, body, size.value)] ?? uint(bytes, body, size.value); break;
      case IDS.CodecID: track.codec = new TextDecoder().decode(bytes.subarray(body, end)); break;
      case IDS.Timecode: clusterTime = uint(bytes, body, size.value); break;
      case IDS.SimpleBlock:
      case IDS.Block: {
        const number = vint(bytes, body);
        const relative = new DataView(bytes.buffer, bytes.byteOffset + body + number.length, 2).getInt16(0);
        result.blocks.push({ track: number.value, ticks: clusterTime + relative });
        break;
      }
      default: break;
    }
    at = end;
  }
  const seconds = (ticks) => ticks * result.timecodeScale / 1e9;
  result.blocks = result.blocks.map(({ track, ticks }) => ({ track, time: seconds(ticks) }));
  if (result.duration !== null) result.duration = seconds(result.duration);
  return result;
}
