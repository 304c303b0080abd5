/**
 * Per-drop instance ground truth: which drop each pixel shows (a 16-bit instance image whose values
 * are the drops' `instance` numbers in drops.jsonl) and the same as COCO annotations (run-length
 * encoded masks, as pycocotools reads them), for segmentation and detection tools.
 */

/** The largest instance number a 16-bit image holds. */
export const MAX_INSTANCE = 65535;

/**
 * A drop's instance number: its stable id folded into 1…65535 ((id − 1) mod 65535 + 1). The same
 * for the drop in every frame it lives, and without state, so that a shard starting mid-clip
 * numbers drops as the whole run does; two drops alive at once share a number only when 65,535
 * drops were born in between (the render warns when that happens in a frame).
 */
export function instanceOf(id: number): number {
  return ((id - 1) % MAX_INSTANCE) + 1;
}

/**
 * The instance image of a frame, rows from the top: `ids` is the instance pass read back (RGBA8,
 * rows from the top, the drop's place in the drop buffer + 1 in RGB), `drawn` maps a place
 * to the drop's stable id, `coverage` is the normal map's. A pixel gets its
 * drop's instance exactly where the mask (coverage × 255, rounded) is 128 or more, so the mask and
 * the instances agree pixel for pixel. Returns the image and the places seen.
 */
export function instanceImage(ids: Uint8Array, width: number, height: number, drawn: Int32Array, coverage: Float32Array): { image: Uint16Array; places: Set<number> } {
  const image = new Uint16Array(width * height);
  const places = new Set<number>();
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const p = y * width + x;
      if (Math.round(coverage[p] * 255) < 128) continue;
      const k = 4 * p;
      const place = ids[k] + 256 * ids[k + 1] + 65536 * ids[k + 2] - 1;
      if (place < 0 || place >= drawn.length) continue;
      places.add(place);
      image[p] = instanceOf(drawn[place]);
    }
  }
  return { image, places };
}

export interface CocoAnnotation {
  id: number;
  image_id: number;
  category_id: number;
  /** Uncompressed RLE: column-major runs, starting with the background's. */
  segmentation: { size: [number, number]; counts: number[] };
  area: number;
  bbox: [number, number, number, number];
  iscrowd: 0;
  /** The drop's stable id (drops.jsonl `id`) and its number in the instance image. */
  track_id: number;
  instance: number;
}

/**
 * The annotations of one frame's instance image: one per instance number present, with its mask
 * as COCO's uncompressed RLE (column-major runs, first the zeros), area in pixels and bounding box.
 * Annotation ids are frame × 65536 + instance: unique in a run, and the same in any shard.
 */
export function cocoAnnotations(image: Uint16Array, width: number, height: number, frame: number, idOf: (instance: number) => number): CocoAnnotation[] {
  const boxes = new Map<number, { x0: number; y0: number; x1: number; y1: number; area: number }>();
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const v = image[y * width + x];
      if (v === 0) continue;
      const b = boxes.get(v);
      if (b === undefined) boxes.set(v, { x0: x, y0: y, x1: x, y1: y, area: 1 });
      else {
        b.x0 = Math.min(b.x0, x);
        b.x1 = Math.max(b.x1, x);
        b.y0 = Math.min(b.y0, y);
        b.y1 = Math.max(b.y1, y);
        b.area++;
      }
    }
  }
  const out: CocoAnnotation[] = [];
  for (const instance of [...boxes.keys()].sort((a, b) => a - b)) {
    const b = boxes.get(instance)!;
    // runs over the columns of the box only, the pixels before and after folded into the first and last runs
    const counts: number[] = [];
    let value = 0;
    let run = b.x0 * height;
    for (let x = b.x0; x <= b.x1; x++) {
      for (let y = 0; y < height; y++) {
        const inside = image[y * width + x] === instance ? 1 : 0;
        if (inside === value) run++;
        else {
          counts.push(run);
          value = inside;
          run = 1;
        }
      }
    }
    const after = (width - 1 - b.x1) * height;
    if (value === 0) run += after;
    else {
      counts.push(run);
      run = after;
    }
    if (run > 0) counts.push(run);
    out.push({
      id: frame * 65536 + instance,
      image_id: frame,
      category_id: 1,
      segmentation: { size: [height, width], counts },
      area: b.area,
      bbox: [b.x0, b.y0, b.x1 - b.x0 + 1, b.y1 - b.y0 + 1],
      iscrowd: 0,
      track_id: idOf(instance),
      instance,
    });
  }
  return out;
}

/** The COCO file's categories: one, the drop. */
export const COCO_CATEGORIES = [{ id: 1, name: 'raindrop', supercategory: 'water' }] as const;
