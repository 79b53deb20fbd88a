/* Serve the Jupyter widgets HTML manager from this site (no CDN), see grader/site/build.py.
 *
 * embed-amd.js defines the AMD modules "@jupyter-widgets/html-manager" and
 * "@jupyter-widgets/html-manager/dist/libembed-amd"; each finds its font files (Font Awesome
 * icons) in the folder of its own module URL, which RequireJS derives from its `paths`. Point both
 * into the vendored folder, relative to this script, so it works at any page depth and under any
 * base URL. Loaded by widgets-loader.js after require.js and before embed-amd.js.
 */
(function () {
  "use strict";
  var here = document.currentScript && document.currentScript.src;
  if (!here || typeof window.require === "undefined" || !window.require.config) {
    throw new Error("widgets-config.js: load it with a <script src> right after require.js");
  }
  var dist = new URL("vendor/html-manager/", here).href;
  window.__jupyter_widgets_assets_path__ = dist;
  window.require.config({
    paths: {
      "@jupyter-widgets/html-manager/dist": dist.replace(/\/$/, ""),
      "@jupyter-widgets/html-manager": dist + "html-manager"
    }
  });
})();
