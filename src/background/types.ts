/** The background interface lives with the renderer that samples it (render/types.ts). */
export type { BackgroundSource } from '../render/types';
