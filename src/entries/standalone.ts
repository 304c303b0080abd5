/**
 * The standalone file (dist/windshield-rain.js): the whole API with three.js and lil-gui bundled,
 * and <windshield-rain> registered, for a plain `<script type="module">` without an import map.
 */
import './element';

export * from '../lib';
