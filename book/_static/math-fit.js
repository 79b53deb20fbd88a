/* Fit display equations to their box on narrow screens (MathJax 3 does not break lines).
 *
 * After MathJax has typeset the page (and on resize), a display equation wider than its box is
 * scaled down to fit, to no less than MIN of its size; one that would need more keeps its size
 * and scrolls (such an equation should be broken into lines in the source). Deferred after
 * MathJax; on a page without math it does nothing.
 */
(function () {
  "use strict";
  var MIN = 0.6;
  var mj = window.MathJax;
  if (!mj || !mj.startup || !mj.startup.promise) {
    return;
  }
  // Reads, then writes, then reads: one layout per pass, not one per equation.
  function fit() {
    var eqs = Array.prototype.slice.call(
      document.querySelectorAll('mjx-container[display="true"]'));
    var resized = eqs.filter(function (eq) { return eq.style.fontSize; });
    resized.forEach(function (eq) {
      eq.style.fontSize = "";
      eq.classList.remove("kinlab-fitted");
    });
    var scales = eqs.map(function (eq) {
      var box = eq.clientWidth, wide = eq.scrollWidth;
      return box > 0 && wide > box + 1 ? Math.max(MIN, Math.floor(box / wide * 100) / 100) : 1;
    });
    eqs.forEach(function (eq, i) {
      if (scales[i] < 1) {
        eq.style.fontSize = Math.round(scales[i] * 100) + "%";
      }
    });
    eqs.forEach(function (eq, i) {
      if (scales[i] < 1 && eq.scrollWidth <= eq.clientWidth + 1) {
        eq.classList.add("kinlab-fitted");
      }
    });
  }
  var timer = null;
  mj.startup.promise.then(function () {
    fit();
    window.addEventListener("resize", function () {
      clearTimeout(timer);
      timer = setTimeout(fit, 150);
    });
  });
})();
