/**
 * Stylesheets of <windshield-rain>, as text for constructable stylesheets (adoptedStyleSheets:
 * allowed under a strict style-src CSP, unlike <style> text).
 */
// lil-gui's own stylesheet, a copy of the installed package's (see the file's header)
import lilGuiCss from './lil-gui.min.css?inline';

export const GUI_CSS: string = lilGuiCss;

// :host gives an empty box a 2:1 default of 640 × 320 CSS px; any size the page sets wins.
export const ELEMENT_CSS = `
:host {
  display: block;
  position: relative;
  width: 640px;
  max-width: 100%;
  aspect-ratio: 2 / 1;
  overflow: hidden;
  contain: content;
  background: #1b1d1f;
  color: #f2f2f2;
  font: 12px/1.3 system-ui, sans-serif;
}
:host([hidden]) { display: none; }
.canvas { position: absolute; inset: 0; width: 100%; height: 100%; display: block; }
.labels { position: absolute; inset: 8px 8px auto 8px; display: flex; justify-content: space-between; pointer-events: none; }
.labels[hidden], .message[hidden], .play[hidden] { display: none; }
.label { background: rgb(0 0 0 / 0.55); padding: 3px 7px; border-radius: 4px; }
.message {
  position: absolute; left: 50%; bottom: 12px; transform: translateX(-50%); max-width: 80%;
  background: rgb(20 20 20 / 0.85); padding: 6px 10px; border-radius: 5px; text-align: center;
}
.play {
  position: absolute; left: 50%; top: 50%; transform: translate(-50%, -50%);
  font: inherit; font-size: 15px; color: inherit; background: rgb(0 0 0 / 0.6);
  border: 1px solid rgb(255 255 255 / 0.5); border-radius: 20px; padding: 8px 18px; cursor: pointer;
}
.play:focus-visible { outline: 2px solid #8ab4f8; outline-offset: 2px; }
.gui { position: absolute; top: 0; right: 0; max-height: 100%; overflow: auto; }
`;
