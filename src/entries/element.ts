/**
 * `windshield-rain/element`: registers <windshield-rain> on import (the package's only module with
 * a side effect; `sideEffects` in package.json names it).
 */
import { defineWindshieldElement } from '../widget/element';

defineWindshieldElement();

export { WindshieldRainElement, defineWindshieldElement, WINDSHIELD_TAG } from '../widget/element';
export type { WindshieldRainAttributes, WindshieldRainOwnAttributes, WindshieldRainProps } from './jsx';
