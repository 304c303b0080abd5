import {
  DataTexture,
  LinearFilter,
  LinearMipmapLinearFilter,
  NoColorSpace,
  RGBAFormat,
  RepeatWrapping,
  Texture,
  TextureLoader,
  UnsignedByteType,
} from 'three';

/**
 * Largest side of the micro-droplet map as uploaded, px: the backgrounds' cap (MAX_PICTURE_SIZE in
 * src/background/imageSource.ts, which this layer cannot import). The shipped map is 512²; a
 * bigger one is scaled down to fit before upload, off the main thread.
 */
export const MAX_MAP_SIZE = 4096;

export interface MicroDropletOptions {
  /**
   * URL of the precomputed micro-droplet map; null loads nothing (the layer stays dry until
   * setTexture()). Default: the map shipped beside the code ({@link defaultMicroDropletUrl}).
   */
  url?: string | null;
  /** A texture to use instead of loading one (not owned: the caller disposes it). */
  texture?: Texture;
  /** Glass covered by one tile of the map, m. Default 0.1 (10 tiles across 1 m). */
  tileSize?: number;
  /** Called when the map fails to load (the dry fallback stays). */
  onError?: (message: string) => void;
  /** Largest width or height uploaded, px, at most (and by default) {@link MAX_MAP_SIZE}: a bigger map is scaled down to fit. */
  maxSize?: number;
}

/**
 * The default URL of the micro-droplet map: the file shipped beside the code, found relative to
 * this module, so it resolves from the standalone file, through a bundler (which copies it like
 * any asset) and under any sub-path.
 */
export function defaultMicroDropletUrl(): string {
  return new URL('../assets/microdroplets.webp', import.meta.url).href;
}

/**
 * The precomputed micro-droplet layer of paper §4.2 (src/mist generates it): a tileable map laid
 * over the glass `tileSize` metres per tile, repeat-wrapped and mipmapped (at driving distance a
 * screen pixel covers many micro-droplets, and the mip chain gives their average). Until the map
 * arrives a 1×1 'no mist' texture stands in.
 */
export class MicroDropletMap {
  /** RGBA8, tileable: RG = droplet normal xy × ½ + ½ (+y = up the slope), B = thickness 0…1, A = coverage. */
  texture: Texture;
  /** m per tile. */
  tileSize: number;
  /** Texels across one tile (1 for the fallback), for the pixel-footprint estimate. */
  get texelsPerTile(): number {
    const image = this.texture.image as { width?: number } | null;
    return image?.width ?? 1;
  }

  private readonly fallback: DataTexture;
  private loaded: Texture | null = null;
  /** The page's shared copy behind `loaded`, and the one on its way (the latest load()). */
  private held: SharedMap | null = null;
  private pending: SharedMap | null = null;
  private disposed = false;
  private readonly onError: ((message: string) => void) | undefined;
  private readonly maxSize: number;
  // bumped by every load(): an answer for an address no longer asked for is dropped
  private request = 0;

  constructor(options: MicroDropletOptions = {}) {
    this.tileSize = options.tileSize ?? 0.1;
    this.onError = options.onError;
    const maxSize = options.maxSize;
    this.maxSize = typeof maxSize === 'number' && maxSize >= 1 && maxSize <= MAX_MAP_SIZE ? Math.floor(maxSize) : MAX_MAP_SIZE;
    // 'no mist': flat normal, zero thickness, zero coverage
    this.fallback = new DataTexture(new Uint8Array([128, 128, 0, 0]), 1, 1, RGBAFormat, UnsignedByteType);
    this.fallback.wrapS = this.fallback.wrapT = RepeatWrapping;
    this.fallback.needsUpdate = true;
    this.texture = options.texture ?? this.fallback;
    if (!options.texture) this.load(options.url);
  }

  /**
   * Loads the map from `url` (undefined: the shipped map; null: none, the layer stays dry). The
   * map in use stays until the new one has arrived; a failure keeps it and calls onError.
   */
  load(url: string | null | undefined): void {
    const address = url === undefined ? defaultMicroDropletUrl() : url;
    const request = ++this.request;
    this.pending?.release(); // superseded: its answer is dropped
    this.pending = null;
    if (!address) {
      this.use(null);
      return;
    }
    const current = (): boolean => !this.disposed && request === this.request;
    const failed = (why: string): void => {
      if (current()) this.onError?.(`micro-droplet map ${address} did not load${why}; the glass shows no mist`);
    };
    if (typeof createImageBitmap !== 'function' || typeof fetch !== 'function') {
      // no off-thread decoding here: an image element, uploaded as it is
      new TextureLoader().load(
        address,
        (texture) => {
          if (!current()) {
            texture.dispose();
            return;
          }
          MicroDropletMap.configure(texture);
          this.use(texture, null);
        },
        undefined,
        () => failed(''),
      );
      return;
    }
    const shared = acquireMap(address, this.maxSize);
    this.pending = shared;
    shared.texture.then(
      (texture) => {
        if (!current()) return;
        this.pending = null;
        this.use(texture, shared);
      },
      (error: unknown) => {
        if (!current()) return;
        this.pending = null;
        shared.release();
        failed(error instanceof MapTooLarge ? ` (${error.message})` : '');
      },
    );
  }

  /** Shows `texture` (from `shared`, or this map's own where null) and gives back the one before. */
  private use(texture: Texture | null, shared: SharedMap | null = null): void {
    const previous = this.loaded;
    const previousShared = this.held;
    if (this.texture === previous || this.texture === this.fallback) this.texture = texture ?? this.fallback;
    this.loaded = texture;
    this.held = shared;
    if (previousShared !== null) previousShared.release();
    else previous?.dispose();
  }

  /** Repeat-wrapped, mipmapped, raw data (no colour space): what the layer needs of its map. */
  static configure(texture: Texture): void {
    texture.wrapS = texture.wrapT = RepeatWrapping;
    texture.minFilter = LinearMipmapLinearFilter;
    texture.magFilter = LinearFilter;
    texture.generateMipmaps = true;
    texture.colorSpace = NoColorSpace;
    texture.anisotropy = 4;
    texture.needsUpdate = true;
  }

  /** Uses `texture` (not owned) from now on; null returns to the dry fallback. */
  setTexture(texture: Texture | null): void {
    this.texture = texture ?? this.loaded ?? this.fallback;
  }

  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    this.fallback.dispose();
    this.pending?.release();
    this.pending = null;
    if (this.held !== null) this.held.release();
    else this.loaded?.dispose();
    this.held = null;
    this.loaded = null;
  }
}

/** One user's hold on a page-wide copy of a map (acquireMap); release() is idempotent. */
interface SharedMap {
  readonly texture: Promise<Texture>;
  release(): void;
}

/**
 * The maps loaded on this page, by cap and address: every windshield (they draw with one shared
 * renderer) uses one fetch, one decode and one texture per map; the last release disposes it.
 */
const sharedMaps = new Map<string, { texture: Promise<Texture>; users: number; loaded: Texture | null }>();

function acquireMap(url: string, maxSize: number): SharedMap {
  const key = `${maxSize} ${url}`;
  let entry = sharedMaps.get(key);
  if (entry === undefined) {
    const made = { texture: loadMicroDropletTexture(url, maxSize), users: 0, loaded: null as Texture | null };
    made.texture.then(
      (texture) => (made.loaded = texture),
      // a failed load is forgotten, so that the next load() asks again
      () => {
        if (sharedMaps.get(key) === made) sharedMaps.delete(key);
      },
    );
    sharedMaps.set(key, (entry = made));
  }
  const held = entry;
  held.users++;
  let released = false;
  return {
    texture: held.texture,
    release: () => {
      if (released) return;
      released = true;
      if (--held.users > 0) return;
      if (sharedMaps.get(key) === held) sharedMaps.delete(key);
      // a loaded map goes at once, with the windshield that held it last; one still loading when it arrives
      if (held.loaded !== null) held.loaded.dispose();
      else held.texture.then((texture) => texture.dispose(), () => {});
    },
  };
}

/** How many maps the page holds now (tests). */
export function heldMicroDropletMaps(): number {
  return sharedMaps.size;
}

/** How many of them have loaded (tests). */
export function loadedMicroDropletMaps(): number {
  let n = 0;
  for (const entry of sharedMaps.values()) if (entry.loaded !== null) n++;
  return n;
}

/** A map that could not be scaled down to the cap here. */
class MapTooLarge extends Error {}

/**
 * Fetches and decodes the micro-droplet map at `url` off the main thread (createImageBitmap), scaled
 * down to fit `maxSize` px (default {@link MAX_MAP_SIZE}) where it is larger, and gives it as a
 * texture configured for the layer (MicroDropletMap.configure) whose disposal closes the bitmap.
 * Raw data as stored: no premultiplied alpha (A is the coverage), no colour conversion; rows
 * flipped as an image element's would be (WebGL ignores flipY for bitmaps). Rejects when the map
 * does not load or cannot be decoded.
 */
export async function loadMicroDropletTexture(url: string, maxSize = MAX_MAP_SIZE): Promise<Texture> {
  const response = await fetch(url);
  if (!response.ok) throw new Error(`HTTP ${response.status}`);
  const blob = await response.blob();
  const raw = { premultiplyAlpha: 'none', colorSpaceConversion: 'none' } as const;
  let bitmap = await createImageBitmap(blob, { ...raw, imageOrientation: 'flipY' });
  const { width, height } = bitmap;
  if (Math.max(width, height) > maxSize) {
    const scale = maxSize / Math.max(width, height);
    const w = Math.max(1, Math.round(width * scale));
    const h = Math.max(1, Math.round(height * scale));
    let scaled: ImageBitmap | null = null;
    try {
      scaled = await createImageBitmap(bitmap, { ...raw, resizeWidth: w, resizeHeight: h, resizeQuality: 'high' });
    } catch {
      scaled = null;
    }
    bitmap.close();
    if (scaled === null || scaled.width !== w || scaled.height !== h) {
      // a browser that cannot resize a bitmap: the map is not uploaded at a size the GPU may refuse
      scaled?.close();
      throw new MapTooLarge(`${width} × ${height} px is larger than ${maxSize} px and this browser cannot scale it down`);
    }
    bitmap = scaled;
  }
  const texture = new Texture(bitmap);
  texture.flipY = false;
  MicroDropletMap.configure(texture);
  texture.addEventListener('dispose', () => bitmap.close());
  return texture;
}
