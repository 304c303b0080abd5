/**
 * The standalone file (dist/lib/windshield-rain.js): the whole API with three.js and lil-gui
 * bundled, and <windshield-rain> registered, for a plain `<script type="module">` without an
 * import map.
 */
import { defineWindshieldElement } from '../widget/element';

defineWindshieldElement();

export * from './index';
