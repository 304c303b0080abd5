import {
  DataTexture,
  LinearFilter,
  LinearMipmapLinearFilter,
  NoColorSpace,
  RGBAFormat,
  RepeatWrapping,
  TextureLoader,
  UnsignedByteType,
  type Texture,
} from 'three';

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
  private disposed = false;
  private readonly onError: ((message: string) => void) | undefined;
  // bumped by every load(): an answer for an address no longer asked for is dropped
  private request = 0;

  constructor(options: MicroDropletOptions = {}) {
    this.tileSize = options.tileSize ?? 0.1;
    this.onError = options.onError;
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
    if (!address) {
      this.use(null);
      return;
    }
    new TextureLoader().load(
      address,
      (texture) => {
        if (this.disposed || request !== this.request) {
          texture.dispose();
          return;
        }
        MicroDropletMap.configure(texture);
        this.use(texture);
      },
      undefined,
      () => {
        if (!this.disposed && request === this.request) this.onError?.(`micro-droplet map ${address} did not load; the glass shows no mist`);
      },
    );
  }

  private use(texture: Texture | null): void {
    const previous = this.loaded;
    if (this.texture === previous || this.texture === this.fallback) this.texture = texture ?? this.fallback;
    this.loaded = texture;
    previous?.dispose();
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
    this.disposed = true;
    this.fallback.dispose();
    this.loaded?.dispose();
    this.loaded = null;
  }
}
