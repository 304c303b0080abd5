import type { BackgroundSpec } from './fallback';

const IMAGE_EXTENSION = /\.(png|jpe?g|webp|gif|avif|bmp|svg)(?:[?#]|$)/i;

/**
 * A background for a URL: `webcam`, `road` or `night` (the road at night, also `road-night`) by name (any case), a picture by its extension (png,
 * jpg, webp, gif, avif, bmp, svg) or a `data:image/` URL, otherwise a video.
 */
export function backgroundFromUrl(url: string): BackgroundSpec {
  const trimmed = typeof url === 'string' ? url.trim() : '';
  const keyword = trimmed.toLowerCase();
  if (keyword === '' || keyword === 'road') return { kind: 'road' };
  if (keyword === 'night' || keyword === 'road-night') return { kind: 'road', lighting: 'night' };
  if (keyword === 'webcam') return { kind: 'webcam' };
  if (keyword.startsWith('data:')) return { kind: keyword.startsWith('data:image/') ? 'image' : 'video', url: trimmed };
  return { kind: IMAGE_EXTENSION.test(trimmed) ? 'image' : 'video', url: trimmed };
}
