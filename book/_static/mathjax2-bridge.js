/* Bridge the MathJax 2 call of ipywidgets 8 to the MathJax 3 of the site, see grader/site/build.py.
 *
 * ipywidgets typesets widget labels with `MathJax.Hub.Queue(["Typeset", MathJax.Hub, element])`,
 * a MathJax 2 API; MathJax 3 has no `Hub`, so every widget with a description would throw.
 * This adds a small `Hub` to the page's MathJax configuration. The page's own math is typeset
 * when the site is built and MathJax is not loaded (grader/site/math.py): a label with TeX in
 * it (`$`, `\(`, `\[`) gets MathJax from math-fit.js (window.kinlabMathJax) and is typeset;
 * one without is left as it is. On a page without math (no MathJax) it does nothing.
 */
(function () {
  "use strict";
  if (!window.MathJax || window.MathJax.Hub) {
    return;
  }
  var TEX = /\$|\\\(|\\\[/;
  function typeset(element) {
    if (!element || !TEX.test(element.textContent || "") || !window.kinlabMathJax) {
      return Promise.resolve();
    }
    return window.kinlabMathJax().then(function (mj) { return mj.typesetPromise([element]); });
  }
  function run(job) {
    if (typeof job === "function") {
      return Promise.resolve().then(job);
    }
    if (Array.isArray(job) && job[0] === "Typeset") {
      return typeset(job[2]);
    }
    return Promise.resolve();
  }
  var hub = {
    Queue: function () {
      var jobs = Array.prototype.slice.call(arguments);
      var chain = Promise.resolve();
      jobs.forEach(function (job) {
        chain = chain.then(function () { return run(job); });
      });
      chain.catch(function (err) { console.warn("MathJax bridge:", err); });
      return chain;
    },
    Typeset: function (element, callback) {
      return typeset(element).then(callback);
    },
    Config: function () {},
    Register: { StartupHook: function () {}, MessageHook: function () {} }
  };
  window.MathJax.Hub = hub;
  // MathJax, once loaded, replaces window.MathJax: the Hub goes on the new one too
  document.addEventListener("DOMContentLoaded", function () {
    if (window.kinlabMathJax) {
      var get = window.kinlabMathJax;
      window.kinlabMathJax = function () {
        return get().then(function (mj) {
          mj.Hub = mj.Hub || hub;
          return mj;
        });
      };
    }
  });
})();
