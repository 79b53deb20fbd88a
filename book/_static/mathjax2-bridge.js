/* Bridge the MathJax 2 call of ipywidgets 8 to the MathJax 3 that Sphinx loads, see grader/site.py.
 *
 * ipywidgets typesets widget labels with `MathJax.Hub.Queue(["Typeset", MathJax.Hub, element])`,
 * a MathJax 2 API; MathJax 3 has no `Hub`, so every widget with a description would throw.
 * Deferred after MathJax 3 (which is deferred too), this adds a small `Hub` that forwards to
 * `MathJax.typesetPromise`. On a page without math (no MathJax) it does nothing.
 */
(function () {
  "use strict";
  var mj = window.MathJax;
  if (!mj || !mj.version || mj.Hub) {
    return;
  }
  function ready() {
    return (mj.startup && mj.startup.promise) || Promise.resolve();
  }
  function typeset(elements) {
    return ready().then(function () {
      return mj.typesetPromise ? mj.typesetPromise(elements) : undefined;
    });
  }
  function run(job) {
    if (typeof job === "function") {
      return ready().then(job);
    }
    if (Array.isArray(job) && job[0] === "Typeset") {
      var target = job[2];
      return typeset(target ? [target] : undefined);
    }
    return Promise.resolve();
  }
  mj.Hub = {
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
      return typeset(element ? [element] : undefined).then(callback);
    },
    Config: function () {},
    Register: { StartupHook: function () {}, MessageHook: function () {} }
  };
})();
